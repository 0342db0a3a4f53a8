// Each scenario script runs to its verdict through real asnd, asnr and asna processes; the
// registry's JSONL is checked against the thesis' logged values (spec/thesis-logs.json).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "daemons.hpp"

using nlohmann::json;

namespace {

json thesis(const std::string& example) {
    std::ifstream in(ASN_THESIS_LOGS);
    return json::parse(in).at("examples").at(example);
}

std::map<int, json> steps_of(const std::string& jsonl) {
    std::map<int, json> steps;
    std::istringstream in(jsonl);
    std::string line;
    while (std::getline(in, line)) {
        json r = json::parse(line);
        if (r.at("type") == "step") steps[r.at("step").get<int>()] = r;
    }
    return steps;
}

bool close_to(double got, double want) {
    return std::fabs(got - want) / std::max(1.0, std::fabs(want)) <= 1e-5;
}

// Every value, selection and threshold the thesis logged for example, in the run's JSONL.
void check_against_thesis(const std::string& jsonl, const std::string& example) {
    const json ref = thesis(example);
    const auto steps = steps_of(jsonl);
    for (const auto& [step, logged] : ref.at("logged").items()) {
        INFO(example << " step " << step);
        const int s = std::stoi(step);
        REQUIRE(steps.count(s) == 1);
        const json& got = steps.at(s);
        for (const char* phase : {"before", "after"}) {
            INFO(phase);
            if (logged.at(phase).is_null()) {
                CHECK(got.at(phase).is_null());
                continue;
            }
            REQUIRE(got.at(phase).is_object());
            for (const auto& [skill, value] : logged.at(phase).items()) {
                INFO(skill << " want " << value << " got " << got.at(phase).value(skill, json()));
                CHECK(close_to(got.at(phase).at(skill).get<double>(), value.get<double>()));
            }
        }
    }
    for (const auto& [step, skill] : ref.at("logged_selections").items()) {
        INFO(example << " selection at step " << step);
        CHECK(steps.at(std::stoi(step)).at("selected") == skill);
    }
    for (const auto& [step, threshold] : ref.at("logged_thresholds").items()) {
        INFO(example << " threshold at step " << step);
        CHECK(close_to(steps.at(std::stoi(step)).at("threshold").get<double>(), threshold.get<double>()));
    }
}

// The skills selected, in order.
std::vector<std::string> selections(const std::string& jsonl) {
    std::vector<std::string> out;
    for (const auto& [n, r] : steps_of(jsonl)) {
        if (!r.at("selected").is_null()) out.push_back(r.at("selected").get<std::string>());
    }
    return out;
}

std::vector<std::string> records_of_type(const std::string& jsonl, const std::string& type) {
    std::vector<std::string> out;
    std::istringstream in(jsonl);
    std::string line;
    while (std::getline(in, line)) {
        if (json::parse(line).at("type") == type) out.push_back(line);
    }
    return out;
}

}  // namespace

TEST_CASE("The cat walk cycle reproduces every value the thesis logged") {
    Daemons d;
    const Run r = d.asna({script("cat-step.tcl")});
    INFO(r.out);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("flexion-reflex at step 36, extension-reflex at step 45"));
    check_against_thesis(d.log("cat-step.jsonl"), "cat");
}

TEST_CASE("Dude Take 1 opens the door in the thesis' order and with its values") {
    Daemons d;
    const Run r = d.asna({script("dude-take1.tcl")});
    INFO(r.out);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("door-is-open T after 23 steps"));
    // Where the registry really writes, whatever asna's own environment says.
    const std::string dir = std::filesystem::canonical(d.log_dir()).string();
    CHECK_THAT(r.out, Catch::Contains("logs: " + dir + "/dude-take1.log and " + dir + "/dude-take1.jsonl"));
    const std::string jsonl = d.log("dude-take1.jsonl");
    CHECK(selections(jsonl) ==
          std::vector<std::string>{"locate-door", "put-down-glass", "stand-up", "walk-to-door", "open-door"});
    check_against_thesis(jsonl, "dude-take1");
}

TEST_CASE("Dude Take 2 closes the window while walking, then opens the door") {
    Daemons d;
    const Run r = d.asna({script("dude-take2.tcl")});
    INFO(r.out);
    REQUIRE(r.status == 0);
    const std::string jsonl = d.log("dude-take2.jsonl");
    CHECK(selections(jsonl) == std::vector<std::string>{"locate-door", "put-down-glass", "stand-up",
                                                        "walk-to-door", "close-window", "open-door"});
    // close-window was selected while walk-to-door had not completed.
    const auto completions = records_of_type(jsonl, "completed");
    std::size_t walk_done = 0;
    for (std::size_t i = 0; i < completions.size(); ++i) {
        if (json::parse(completions[i]).at("skill") == "walk-to-door") walk_done = i;
    }
    CHECK(json::parse(completions.at(walk_done - 1)).at("skill") == "close-window");
    check_against_thesis(jsonl, "dude-take2");
}

TEST_CASE("Dude Take 3: walk-to-door is disabled and amputated, a second asna's crawl-to-door is used") {
    Daemons d;
    const Run r = d.asna({script("dude-take3.tcl")});
    INFO(r.out);
    REQUIRE(r.status == 0);
    const std::string jsonl = d.log("dude-take3.jsonl");
    CHECK(selections(jsonl) == std::vector<std::string>{"locate-door", "put-down-glass", "stand-up", "walk-to-door",
                                                        "fall-down", "crawl-to-door", "open-door"});
    const auto disabled = records_of_type(jsonl, "disabled-agent");
    REQUIRE(disabled.size() == 1);
    CHECK_THAT(disabled[0], Catch::Contains("walk-to-door"));
    bool amputated = false;
    for (const auto& a : records_of_type(jsonl, "amputated-agent")) {
        amputated = amputated || a.find("walk-to-door") != std::string::npos;
    }
    CHECK(amputated);
    check_against_thesis(jsonl, "dude-take3");
    // The text log lists the skills as the thesis' log did at step 34: fall-down registered
    // after sit-down, walk-to-door gone, crawl-to-door last.
    const std::string text = d.log("dude-take3.log");
    const auto at = text.find("**** Time Step [34]:\n");
    REQUIRE(at != std::string::npos);
    std::istringstream in(text.substr(text.find("Skills' activation level before decay:\n", at)));
    std::vector<std::string> names;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line) && line.rfind("skill <", 0) == 0) names.push_back(line.substr(7, line.find('>') - 7));
    CHECK(names == std::vector<std::string>{"locate-door", "open-door", "close-door", "stand-up", "sit-down",
                                            "fall-down", "pick-up-glass", "put-down-glass", "crawl-to-door"});
}

TEST_CASE("The robot sprayer/sander reaches both goals") {
    Daemons d;
    const Run r = d.asna({script("dtrt.tcl")});
    INFO(r.out);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("board-sanded T and self-painted T after"));
    const auto chosen = selections(d.log("dtrt.jsonl"));
    CHECK(std::find(chosen.begin(), chosen.end(), "spray-paint-self") != chosen.end());
    // The world applies every entry of the thesis' wrapped lists: picking up the sander
    // empties the robot's one hand, so it puts the sander down to pick up the board.
    CHECK(chosen == std::vector<std::string>{"pick-up-sander", "put-down-sander", "pick-up-board",
                                             "place-board-in-vise", "pick-up-sander", "sand-board-in-vise",
                                             "put-down-sander", "pick-up-sprayer", "spray-paint-self"});
    CHECK_THAT(d.log("dtrt.jsonl"), Catch::Contains(R"("type":"sensor","step":6,"proposition":"hand-is-empty","value":"F")"));
}

TEST_CASE("A scenario run twice in lockstep gives byte-identical JSONL") {
    std::string first;
    std::string second;
    {
        Daemons d;
        REQUIRE(d.asna({script("dude-take2.tcl")}).status == 0);
        first = d.log("dude-take2.jsonl");
    }
    {
        Daemons d;
        REQUIRE(d.asna({script("dude-take2.tcl")}).status == 0);
        second = d.log("dude-take2.jsonl");
    }
    REQUIRE(!first.empty());
    CHECK(first == second);
}

TEST_CASE("A scenario run twice against the same registry: the second run is the first again") {
    Daemons d;
    const Run one = d.asna({script("dude-take2.tcl")});
    REQUIRE(one.status == 0);
    const Run two = d.asna({script("dude-take2.tcl")});
    REQUIRE(two.status == 0);
    // The registry that served the first run begins a new one for the
    // second, under the same name, and keeps the first run's logs.
    INFO(two.out);
    CHECK_THAT(two.out, Catch::StartsWith("Dude Take 2: a door openin', window closin' dude, registry dude-take2\n"));
    const std::string first = d.log("dude-take2.jsonl.1"), second = d.log("dude-take2.jsonl");
    REQUIRE(!first.empty());
    CHECK(first == second);
}

TEST_CASE("A scenario fails with status 1 when its goal is out of reach") {
    Daemons d;
    // Take 1 with a budget of 5 steps cannot open the door.
    const std::string source = "source {" + script("dude-take1.tcl") + "}\n"
                               "exit [expr {[dude-take1 $::asna::daemon_port $::asna::daemon_host short 5] ? 0 : 1}]\n";
    std::ofstream(d.log_dir() + "/short.tcl") << source;
    const Run r = d.asna({d.log_dir() + "/short.tcl"});
    INFO(r.out);
    CHECK(r.status == 1);
    CHECK_THAT(r.out, Catch::Contains("door-is-open did not become T within 5 steps: FAILED"));
}
