#include "client_secret.hpp"

#include <cstdlib>
#include <filesystem>

#include "appcom/secret.hpp"

namespace asna {
namespace {

std::string& secret() {
    static std::string s;
    return s;
}

std::string& secret_file() {
    static std::string f;
    return f;
}

}  // namespace

int load_client_secret(Tcl_Interp* interp) {
    secret().clear();
    secret_file().clear();
    const char* env = std::getenv("ASN_SECRET_FILE");
    if (env == nullptr || *env == 0) return TCL_OK;
    std::string text;
    std::string err;
    if (!appcom::load_secret(env, text, err)) {
        const std::string m = "ASN_SECRET_FILE (or --secret-file): " + err;
        Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
        return TCL_ERROR;
    }
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(env, ec);
    secret_file() = ec ? std::string(env) : abs.string();
    secret() = std::move(text);
    return TCL_OK;
}

const std::string& client_secret() { return secret(); }
const std::string& client_secret_file() { return secret_file(); }

}  // namespace asna
