#pragma once
// Asking asnd where a registry is (ASND-registry-info), starting asnd when it is silent.
#include <cstdint>
#include <string>

#include <tcl.h>

namespace asna {

// Asks the daemon at host:port for registry name's address. If nobody answers at host:port
// and that address is on this machine, starts asnd there first. TCL_OK with the registry's
// address, or TCL_ERROR with the reason in interp's result.
int locate_registry(Tcl_Interp* interp, const std::string& host, std::uint16_t port,
                    const std::string& name, std::string& registry_host,
                    std::uint16_t& registry_port);

// True when host names an address of this machine (loopback, or one it can bind).
bool is_local_address(const std::string& host);

// Runs `asnd --listen host:port` (asnd beside the running executable, given asna's secret
// file if it has one), which returns once it listens. False, with why, if it could not be
// started.
bool start_daemon(const std::string& host, std::uint16_t port, std::string& why);

}  // namespace asna
