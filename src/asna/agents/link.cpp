// A Connection on Tcl's notifier, in the manner of Tcl's own socket channels.
#include "link.hpp"

#include <poll.h>

#include <vector>

#include "appcom/errors.hpp"
#include "appcom/poll_awake.hpp"
#include "appcom/secret.hpp"
#include "asna/wait.hpp"

namespace asna {

namespace {

// Tcl 8.6 holds a character past U+FFFF as two surrogates, three bytes each, and a NUL as
// C0 80: the registry takes neither as UTF-8 text, and refused a name such as U+1F600 that a
// script file gives it as UTF-8. Frames carry UTF-8; Tcl's own form stays inside asna.
Tcl_Encoding utf8() {
    static const Tcl_Encoding e = Tcl_GetEncoding(nullptr, "utf-8");
    return e;
}

std::string converted(const std::string& text, bool to_wire) {
    Tcl_DString d;
    if (to_wire)
        Tcl_UtfToExternalDString(utf8(), text.data(), static_cast<int>(text.size()), &d);
    else
        Tcl_ExternalToUtfDString(utf8(), text.data(), static_cast<int>(text.size()), &d);
    std::string out(Tcl_DStringValue(&d), static_cast<std::size_t>(Tcl_DStringLength(&d)));
    Tcl_DStringFree(&d);
    return out;
}

// Only text with those forms (surrogates begin with ED, C0 80 is a NUL) needs converting to
// the wire; only text with a 4-byte character, or a NUL, from it.
bool differs_on_wire(const std::string& text, bool to_wire) {
    for (unsigned char c : text)
        if (to_wire ? (c == 0xed || c == 0xc0) : (c >= 0xf0 || c == 0)) return true;
    return false;
}

}  // namespace

std::shared_ptr<Link> Link::open(const std::string& host, std::uint16_t port,
                                 const std::string& secret, std::chrono::milliseconds timeout,
                                 std::string& why, bool* refused) {
    std::error_code ec;
    auto c = appcom::Connection::connect(host, port, timeout, ec, &why);
    if (refused != nullptr) *refused = (ec == appcom::errc::connect_failed);
    if (!c) return nullptr;
    // The listener sends its challenge on accepting, so this wait is short for a live server.
    if (!secret.empty()) {
        std::string auth;
        ec = appcom::authenticate(*c, secret, timeout, &auth);
        if (ec == appcom::errc::receive_timeout && auth.rfind("no challenge", 0) == 0) {
            auth = c->peer() + " sent no challenge within " + std::to_string(timeout.count()) +
                   " ms: it may run without --secret-file";
        }
        if (ec) {
            why = "the shared-secret handshake failed: " + auth;
            return nullptr;
        }
    }
    std::shared_ptr<Link> link(new Link(std::move(c), !secret.empty()));
    link->watch();
    return link;
}

Link::Link(std::unique_ptr<appcom::Connection> c, bool authenticated)
    : conn_(std::move(c)), fd_(conn_->fd()), peer_(conn_->peer()), authenticated_(authenticated) {}

Link::~Link() {
    if (!closed_) Tcl_DeleteFileHandler(fd_);
    if (later_) Tcl_CancelIdleCall(on_later, this);
}

// Writable only while output waits, or the notifier would spin.
void Link::watch() {
    if (closed_ || conn_->closed()) return;
    int mask = TCL_READABLE;
    if (conn_->wants_write()) mask |= TCL_WRITABLE;
    if (mask == watched_) return;
    Tcl_CreateFileHandler(fd_, mask, on_event, this);
    watched_ = mask;
}

// Serves this socket alone for up to kDirectWait, while done() is false. A reply on loopback
// comes within tens of microseconds; waiting for it through Tcl's notifier costs a hand-off to
// and from the notifier thread each time, which halved the rate of closed loops. Whatever else
// arrives meanwhile (timers, the console, other connections) waits at most that long, or, in a
// loop of requests answered that fast, until the loop's next turn of Tcl's event loop (request).
void Link::serve_directly(const std::function<bool()>& done) {
    constexpr auto kDirectWait = std::chrono::milliseconds(2);
    constexpr auto kSpin = std::chrono::microseconds(200);  // awake this long first
    const auto until = std::chrono::steady_clock::now() + kDirectWait;
    while (!closed_ && !done()) {
        const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
            until - std::chrono::steady_clock::now());
        if (left.count() <= 0) return;
        pollfd p{fd_, static_cast<short>(POLLIN | (conn_->wants_write() ? POLLOUT : 0)), 0};
        const int ms = static_cast<int>((left.count() + 999) / 1000);
        if (appcom::poll_awake(&p, 1, kSpin, ms) <= 0) return;
        int mask = 0;
        if (p.revents & (POLLIN | POLLHUP | POLLERR)) mask |= TCL_READABLE;
        if (p.revents & POLLOUT) mask |= TCL_WRITABLE;
        serve(mask);
    }
}

void Link::close(const std::string& why) {
    if (closed_) return;
    auto keep = shared_from_this();  // the handlers may drop the last other reference
    Tcl_DeleteFileHandler(fd_);
    conn_->close();
    closed_ = true;
    close_reason_ = why;
    if (close_) close_(why);
    auto pending = std::move(handlers_);
    handlers_.clear();
    for (auto& [seq, done] : pending) done(nullptr, why);
}

void Link::detach() {
    message_ = nullptr;
    close_ = nullptr;
    observer_ = nullptr;
    handlers_.clear();
}

bool Link::post(appcom::Frame f, std::string& why) {
    if (closed_) {
        why = "connection to " + peer_ + " is closed: " + close_reason_;
        return false;
    }
    f.flags |= appcom::kString;
    std::error_code ec;
    if (differs_on_wire(f.payload, true)) {
        appcom::Frame wire = f;
        wire.payload = converted(f.payload, true);
        ec = conn_->send(wire);
    } else {
        ec = conn_->send(f);
    }
    if (ec) {
        why = conn_->describe(ec);
        if (conn_->closed()) close(why);
        return false;
    }
    if (observer_) observer_(f, true);
    watch();
    return true;
}

int Link::request(Tcl_Interp* interp, appcom::Frame f, appcom::Frame& reply,
                  std::optional<std::chrono::milliseconds> timeout, const std::string& what,
                  const std::function<bool()>& abandon) {
    auto keep = shared_from_this();  // a handler may drop the last other reference meanwhile
    // Every 16th request gives Tcl's event loop a turn first: requests answered within
    // serve_directly's wait never reach the notifier, and a loop of them would starve timers,
    // channels and the other connections.
    static unsigned requests = 0;
    if (++requests % 16 == 0) Tcl_DoOneEvent(TCL_ALL_EVENTS | TCL_DONT_WAIT);
    if (!closed_) {
        f.flags |= appcom::kReplyExpected;
        f.seq = conn_->next_seq();
    }
    std::string why;
    if (!post(f, why)) {
        Tcl_SetObjResult(interp, Tcl_NewStringObj(why.c_str(), -1));
        return TCL_ERROR;
    }
    const std::uint32_t seq = f.seq;
    waiting_[seq];
    const std::function<bool()> done = [&] {
        return closed_ || waiting_[seq].has_value() || (abandon && abandon());
    };
    int code;
    {
        const WaitScope scope(done);  // serve_directly serves handlers too
        serve_directly(done);
        code = timeout ? wait_until(interp, done, *timeout, what) : wait_until(interp, done);
    }
    std::optional<appcom::Frame> got = std::move(waiting_[seq]);
    waiting_.erase(seq);  // a late reply to an abandoned wait is dropped on arrival
    if (code != TCL_OK) return code;
    if (!got) {
        const std::string m = closed_ ? "connection to " + peer_ + " lost while waiting for " + what +
                                            ": " + close_reason_
                                      : "stopped waiting for " + what;
        Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
        Tcl_SetErrorCode(interp, "ASNA", "CONNECTION", nullptr);
        return TCL_ERROR;
    }
    reply = std::move(*got);
    return TCL_OK;
}

bool Link::request_async(appcom::Frame f, ReplyHandler done, std::string& why) {
    if (!closed_) {
        f.flags |= appcom::kReplyExpected;
        f.seq = conn_->next_seq();
    }
    if (!post(f, why)) return false;
    handlers_[f.seq] = std::move(done);
    return true;
}

// A daemon with a secret challenges every connection first; one that asna opened without a
// secret can only be told why it will be dropped.
bool Link::asks_for_secret(const appcom::Frame& f) const {
    return !authenticated_ && !f.has(appcom::kReply) &&
           f.payload.rfind(std::string(appcom::kChallengeWord) + " ", 0) == 0;
}

void Link::on_event(ClientData data, int mask) {
    auto self = static_cast<Link*>(data)->shared_from_this();
    self->serve(mask);
}

void Link::serve(int mask) {
    if (closed_) return;
    if (mask & TCL_WRITABLE) {
        const std::error_code ec = conn_->on_writable();
        if (ec) return close(conn_->describe(ec));
    }
    if (mask & TCL_READABLE) {
        std::vector<appcom::Frame> frames;
        const std::error_code ec = conn_->on_readable(frames);
        std::vector<std::pair<ReplyHandler, appcom::Frame>> answered;
        for (auto& f : frames) {
            if (asks_for_secret(f)) {
                close(peer_ + " asks for a shared secret, and asna has none: set ASN_SECRET_FILE "
                              "or start asna with --secret-file FILE");
                return;
            }
            if (differs_on_wire(f.payload, false)) f.payload = converted(f.payload, false);
            if (observer_) observer_(f, false);
            if (f.has(appcom::kReply)) {
                auto it = waiting_.find(f.seq);
                auto h = handlers_.find(f.seq);
                if (it != waiting_.end()) {
                    it->second = std::move(f);
                } else if (h != handlers_.end()) {
                    answered.emplace_back(std::move(h->second), std::move(f));
                    handlers_.erase(h);
                }
            } else {
                inbox_.push_back(std::move(f));
            }
        }
        // Handlers run after the whole read is sorted, since they may send or close.
        for (auto& [done, f] : answered) done(&f, "");
        if (ec) {
            // What came before the end is handled first (an ASNA-amputated, say); the socket
            // is already closed, so it must leave the notifier now.
            const std::string why =
                ec == appcom::errc::connection_closed ? "closed by " + peer_ : conn_->describe(ec);
            Tcl_DeleteFileHandler(fd_);
            dispatch();
            return close(why);
        }
    }
    watch();
    dispatch();
}

// One message at a time, in order: a handler that waits serves events, and the messages that
// arrive meanwhile queue behind it instead of overtaking it. In a busy run new messages keep
// coming while each is handled (a skill's body completing it lets the registry select the
// next), so one call handles only those already here, and stops early once a wait further up
// the stack (a script's request whose reply came meanwhile) is over, or that wait would last
// as long as the run. The rest is handled when Tcl's loop next has a turn, or by the next
// request's wait.
void Link::dispatch() {
    if (dispatching_) return;
    dispatching_ = true;
    // Once closed nothing can be answered, and the agents have moved on (reconnecting).
    for (std::size_t n = inbox_.size(), done = 0; n > 0 && !inbox_.empty() && !closed_; --n, ++done) {
        if (done > 0 && a_wait_is_over()) break;  // one at least, or a loop of requests starves them
        appcom::Frame f = std::move(inbox_.front());
        inbox_.pop_front();
        if (message_) message_(f);
    }
    dispatching_ = false;
    if (!inbox_.empty() && !closed_ && !later_) {
        Tcl_DoWhenIdle(on_later, this);
        later_ = true;
    }
}

void Link::on_later(ClientData data) {
    auto self = static_cast<Link*>(data)->shared_from_this();
    self->later_ = false;
    self->dispatch();
}

}  // namespace asna
