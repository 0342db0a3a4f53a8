#pragma once
// One appcom connection served by Tcl's event loop: its socket is a Tcl file handler, readable
// always and writable only while output is queued, so agents keep being served while the user
// types or a script vwaits. Replies are matched to waiting requests at once; every other frame
// is handed to the message handler strictly in arrival order, one at a time, even when a
// handler waits (and so serves events) before returning; a message that arrives while others
// are handled waits for the next turn, so a request is not held up by a run that never pauses.
// With a secret, the link proves it holds it (the shared-secret handshake) before anything
// else is sent.
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <tcl.h>

#include "appcom/connection.hpp"

namespace asna {

class Link : public std::enable_shared_from_this<Link> {
public:
    using MessageHandler = std::function<void(const appcom::Frame&)>;
    using CloseHandler = std::function<void(const std::string& why)>;
    using Observer = std::function<void(const appcom::Frame&, bool sent)>;
    // The reply to an asynchronous request, or nullptr (with the reason) if the link went down.
    using ReplyHandler = std::function<void(const appcom::Frame* reply, const std::string& why)>;

    // Connects within timeout and, if secret is not empty, passes the handshake within the
    // same timeout; nullptr and why on failure. refused tells a connection that nobody
    // accepted (worth starting a daemon for) from other failures.
    static std::shared_ptr<Link> open(const std::string& host, std::uint16_t port,
                                      const std::string& secret, std::chrono::milliseconds timeout,
                                      std::string& why, bool* refused = nullptr);
    ~Link();
    Link(const Link&) = delete;
    Link& operator=(const Link&) = delete;

    void on_message(MessageHandler h) { message_ = std::move(h); }
    void on_close(CloseHandler h) { close_ = std::move(h); }
    void observe(Observer o) { observer_ = std::move(o); }
    // Drops every handler, pending asynchronous requests' included: for owners going away.
    void detach();

    // Sends a frame that wants no answer. False, with why, if the link is down.
    bool post(appcom::Frame f, std::string& why);

    // Sends f as a request and serves events until its reply arrives, the link goes down,
    // Ctrl-C, the timeout (none if empty), or abandon() holds. TCL_OK with the reply in reply
    // (which may carry kError); TCL_ERROR with the reason in interp's result. what names the
    // wait in messages.
    int request(Tcl_Interp* interp, appcom::Frame f, appcom::Frame& reply,
                std::optional<std::chrono::milliseconds> timeout, const std::string& what,
                const std::function<bool()>& abandon = {});

    // Sends f as a request without waiting: done runs once, from the event loop, with the
    // reply or with nullptr when the link goes down first. False, with why, if it could not
    // be sent (done is then never called).
    bool request_async(appcom::Frame f, ReplyHandler done, std::string& why);

    bool closed() const { return closed_; }
    const std::string& close_reason() const { return close_reason_; }
    const std::string& peer() const { return peer_; }
    void close(const std::string& why);

private:
    Link(std::unique_ptr<appcom::Connection> c, bool authenticated);
    static void on_event(ClientData data, int mask);
    void serve(int mask);
    void watch();
    void serve_directly(const std::function<bool()>& done);
    void dispatch();
    static void on_later(ClientData data);
    bool asks_for_secret(const appcom::Frame& f) const;

    std::unique_ptr<appcom::Connection> conn_;
    int watched_ = 0;  // the mask the notifier has for fd_
    int fd_;  // kept: the connection forgets its fd when it closes, the notifier must not
    std::string peer_;
    bool authenticated_;  // it passed the handshake: a challenge now is not for us
    bool closed_ = false;
    std::string close_reason_;
    std::map<std::uint32_t, std::optional<appcom::Frame>> waiting_;
    std::map<std::uint32_t, ReplyHandler> handlers_;
    std::deque<appcom::Frame> inbox_;
    bool dispatching_ = false;
    bool later_ = false;  // a dispatch of what is left waits for Tcl's loop (on_later)
    MessageHandler message_;
    CloseHandler close_;
    Observer observer_;
};

}  // namespace asna
