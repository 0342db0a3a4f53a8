// asna::wait_until and Ctrl-C, with real signals through the real handler.
#include <atomic>
#include <csignal>
#include <thread>

#include <unistd.h>
#include <string>

#include <catch2/catch.hpp>

#include "asna/interrupt.hpp"
#include "asna/wait.hpp"
#include "interp.hpp"

using namespace std::chrono_literals;

namespace {

void set_flag(ClientData flag) { *static_cast<bool*>(flag) = true; }
void press_ctrl_c(ClientData) { std::raise(SIGINT); }

std::string error_code(Tcl_Interp* interp) {
    Tcl_Obj* options = Tcl_GetReturnOptions(interp, TCL_ERROR);
    Tcl_IncrRefCount(options);
    Tcl_Obj* key = Tcl_NewStringObj("-errorcode", -1);
    Tcl_IncrRefCount(key);
    Tcl_Obj* code = nullptr;
    Tcl_DictObjGet(nullptr, options, key, &code);
    std::string text = code != nullptr ? Tcl_GetString(code) : "";
    Tcl_DecrRefCount(key);
    Tcl_DecrRefCount(options);
    return text;
}

// A command of this test only: waits for something that never happens.
int wait_forever(ClientData, Tcl_Interp* interp, int, Tcl_Obj* const[]) {
    return asna::wait_until(interp, [] { return false; });
}

// Presses Ctrl-C again and again from its own thread until it is destroyed.
class CtrlCPresser {
public:
    CtrlCPresser()
        : thread_([this] {
              while (!stop_) {
                  kill(getpid(), SIGINT);
                  std::this_thread::sleep_for(20ms);
              }
          }) {}
    ~CtrlCPresser() {
        stop_ = true;
        thread_.join();
    }

private:
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace

TEST_CASE("wait_until returns TCL_OK once done() holds, serving Tcl timers meanwhile") {
    Interp interp;
    bool flag = false;
    Tcl_CreateTimerHandler(10, set_flag, &flag);
    CHECK(asna::wait_until(interp.tcl, [&] { return flag; }, 60s, "the flag") == TCL_OK);
    CHECK(flag);
}

TEST_CASE("wait_until gives up after the timeout with a message naming what it waited for") {
    Interp interp;
    CHECK(asna::wait_until(interp.tcl, [] { return false; }, 20ms, "the reply") == TCL_ERROR);
    CHECK(interp.result() == "timed out after 20 ms waiting for the reply");
    CHECK(error_code(interp.tcl) == "ASNA TIMEOUT");
}

TEST_CASE("Ctrl-C during a command unwinds a wait, through catch, and the next command runs") {
    Interp interp;
    asna::install_interrupt_handler(interp.tcl);
    Tcl_CreateObjCommand(interp.tcl, "wait-forever", wait_forever, nullptr, nullptr);
    Tcl_CreateTimerHandler(10, press_ctrl_c, nullptr);
    const unsigned long before = asna::interrupt_count();
    {
        asna::RunningCommand running;
        CHECK(interp.eval("catch {wait-forever}; set ::after_catch 1") == TCL_ERROR);
        CHECK(asna::interrupt_requested());
    }
    CHECK(interp.result() == "interrupted");
    CHECK(asna::interrupt_count() == before + 1);
    CHECK(Tcl_GetVar2(interp.tcl, "after_catch", nullptr, TCL_GLOBAL_ONLY) == nullptr);
    CHECK(interp.eval("expr {1+1}") == TCL_OK);
    CHECK(interp.result() == "2");
}

TEST_CASE("Ctrl-C stops a pure CPU loop") {
    Interp interp;
    asna::install_interrupt_handler(interp.tcl);
    asna::RunningCommand running;
    CtrlCPresser presser;  // the loop serves no events, so the key comes from another thread
    CHECK(interp.eval("while 1 {}") == TCL_ERROR);
    CHECK(interp.result() == "interrupted");
}

TEST_CASE("Ctrl-C with no command running runs the idle action and ends a wait") {
    Interp interp;
    asna::install_interrupt_handler(interp.tcl);
    int idle = 0;
    asna::set_idle_interrupt_action([&] { ++idle; });
    Tcl_CreateTimerHandler(10, press_ctrl_c, nullptr);
    CHECK(asna::wait_until(interp.tcl, [] { return false; }, 60s, "nothing") == TCL_ERROR);
    asna::set_idle_interrupt_action(nullptr);
    CHECK(idle == 1);
    CHECK(interp.result() == "interrupted");
    CHECK(error_code(interp.tcl) == "ASNA INTERRUPTED");
    CHECK_FALSE(asna::interrupt_requested());
}
