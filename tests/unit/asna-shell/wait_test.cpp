// asna::wait_until and Ctrl-C, with real signals through the real handler.
#include <atomic>
#include <csignal>
#include <thread>

#include <unistd.h>
#include <string>

#include <catch2/catch.hpp>

#include "asna/error_code.hpp"
#include "asna/interrupt.hpp"
#include "asna/wait.hpp"
#include "interp.hpp"

using namespace std::chrono_literals;

namespace {

void set_flag(ClientData flag) { *static_cast<bool*>(flag) = true; }
void press_ctrl_c(ClientData) { std::raise(SIGINT); }

// A command of this test only: waits for something that never happens.
int wait_forever(ClientData, Tcl_Interp* interp, int, Tcl_Obj* const[]) {
    return asna::wait_until(interp, [] { return false; });
}

// Serves a Ctrl-C the way a skill's body does when it runs while an answer is read straight
// from the connection, where no wait sees it; then waits for a flag a timer sets in 30 s, and
// keeps what the wait returned in *data.
int ctrl_c_then_wait(ClientData data, Tcl_Interp* interp, int, Tcl_Obj* const[]) {
    const unsigned long before = asna::interrupt_count();
    std::raise(SIGINT);
    while (asna::interrupt_count() == before) Tcl_DoOneEvent(TCL_ALL_EVENTS);
    while (Tcl_DoOneEvent(TCL_ALL_EVENTS | TCL_DONT_WAIT) != 0) {
    }
    bool flag = false;
    Tcl_TimerToken timer = Tcl_CreateTimerHandler(30000, set_flag, &flag);
    const int code = asna::wait_until(interp, [&] { return flag; });
    Tcl_DeleteTimerHandler(timer);
    *static_cast<int*>(data) = code;
    return code;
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
    CHECK(asna::error_code(interp.tcl) == "ASNA TIMEOUT");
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
    CHECK(asna::error_code(interp.tcl) == "ASNA INTERRUPTED");
    CHECK_FALSE(asna::interrupt_requested());
}

TEST_CASE("A Ctrl-C served earlier in the same command ends a wait before it sleeps") {
    // ASNA-send's wait used to sleep on until the registry's next message when a body run
    // while the answer was read straight from the connection had served the Ctrl-C.
    Interp interp;
    asna::install_interrupt_handler(interp.tcl);
    int waited = -1;
    Tcl_CreateObjCommand(interp.tcl, "ctrl-c-then-wait", ctrl_c_then_wait, &waited, nullptr);
    {
        asna::RunningCommand running;
        CHECK(interp.eval("ctrl-c-then-wait") == TCL_ERROR);
    }
    CHECK(waited == TCL_ERROR);
    CHECK(interp.result() == "interrupted");
    CHECK(interp.eval("expr {1+1}") == TCL_OK);
    CHECK(interp.result() == "2");
}
