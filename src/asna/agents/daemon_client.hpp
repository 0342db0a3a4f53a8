#pragma once
// Asking asnd where a registry is (ASND-registry-info), starting asnd when it is silent.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include <tcl.h>

#include "appcom/frame.hpp"
#include "link.hpp"

namespace asna {

// asnd may have to spawn the registry and wait for its call-back.
inline constexpr std::chrono::milliseconds kLocateTimeout{15000};

// Asks the daemon at host:port for registry name's address. If nobody answers at host:port
// and that address is on this machine, starts asnd there first. TCL_OK with the registry's
// address, or TCL_ERROR with the reason in interp's result.
int locate_registry(Tcl_Interp* interp, const std::string& host, std::uint16_t port,
                    const std::string& name, std::string& registry_host,
                    std::uint16_t& registry_port);

// The pieces of locate_registry, for asking without waiting: a connection to the daemon
// (starting a local asnd that nobody answers for; nullptr with why naming the daemon on
// failure), the request, and the answer's "HOST PORT" (false, with why, if malformed).
std::shared_ptr<Link> open_daemon(const std::string& host, std::uint16_t port, std::string& why);
appcom::Frame registry_info_request(const std::string& name);
bool parse_registry_address(const std::string& where, const std::string& name,
                            const appcom::Frame& reply, std::string& host, std::uint16_t& port,
                            std::string& why);

// True when host names an address of this machine (loopback, or one it can bind).
bool is_local_address(const std::string& host);

// Runs `asnd --listen host:port` (asnd beside the running executable, given asna's secret
// file if it has one), which returns once it listens. False, with why, if it could not be
// started.
bool start_daemon(const std::string& host, std::uint16_t port, std::string& why);

}  // namespace asna
