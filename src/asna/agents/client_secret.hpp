#pragma once
// The shared secret asna proves to daemons started with --secret-file (docs/protocol.md, "The
// shared-secret handshake"): read once from the file ASN_SECRET_FILE names (asna --secret-file
// FILE sets it), then used for every connection asna opens, to asnd and to registries.
#include <string>

#include <tcl.h>

namespace asna {

// Loads the secret named by ASN_SECRET_FILE, or forgets it when the variable is unset or
// empty. TCL_ERROR, with the file and what is wrong with it in interp's result, otherwise.
int load_client_secret(Tcl_Interp* interp);

// The secret, or empty: connections then skip the handshake.
const std::string& client_secret();
// The file it came from (absolute), to hand to an asnd that asna starts.
const std::string& client_secret_file();

}  // namespace asna
