// Options come before FILE; everything after FILE belongs to the script's argv.
#include "options.hpp"

namespace asna {

Options parse_options(int argc, char** argv) {
    Options o;
    int i = 1;
    for (; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h" || a == "--version") {
            // "asna --version extra" is a mistake to point out, as asnd does, not a request.
            for (int j = i + 1; j < argc; ++j) {
                const std::string b = argv[j];
                if (b != "--help" && b != "-h" && b != "--version") {
                    o.action = Options::Action::bad;
                    o.error = "unexpected argument '" + b + "' after " + a;
                    return o;
                }
                if (b != "--version") a = b;  // --help wins, as in asnd
            }
            o.action = a == "--version" ? Options::Action::version : Options::Action::help;
            return o;
        }
        if (a == "-i") {
            o.interactive = true;
            if (i + 1 >= argc) {
                o.action = Options::Action::bad;
                o.error = "option -i needs a FILE";
                return o;
            }
            continue;
        }
        if (a == "--secret-file" || a.rfind("--secret-file=", 0) == 0) {
            const bool inline_value = a.size() > 13;
            if (!inline_value && i + 1 >= argc) {
                o.action = Options::Action::bad;
                o.error = "option --secret-file needs a FILE";
                return o;
            }
            o.secret_file = inline_value ? a.substr(14) : argv[++i];
            if (o.secret_file.empty()) {
                // An empty word (an unset variable, say) names no file: it is not "no secret".
                o.action = Options::Action::bad;
                o.error = "option --secret-file needs a FILE, not an empty word";
                return o;
            }
            continue;
        }
        if (a == "--") {
            ++i;
            break;
        }
        if (a.size() > 1 && a[0] == '-') {
            o.action = Options::Action::bad;
            o.error = "unknown option '" + a + "'";
            return o;
        }
        break;
    }
    if (i < argc) {
        o.file = argv[i];
        o.args.assign(argv + i + 1, argv + argc);
    } else if (o.interactive) {
        o.action = Options::Action::bad;
        o.error = "option -i needs a FILE";
    }
    return o;
}

const char* usage() {
    return "Usage: asna [--secret-file FILE] [-i] [FILE [ARG ...]]\n"
           "       asna --help | --version\n"
           "\n"
           "The Build-a-Dude agent manager: a Tcl 8.6 shell for sensor, goal and skill agents.\n"
           "\n"
           "  (no FILE)    a console when stdin is a terminal; otherwise read commands from\n"
           "               stdin, evaluating each as soon as it is complete\n"
           "  FILE ARG...  source FILE with argv0, argv and argc set, then exit: status 0,\n"
           "               1 if the script failed, N if it called exit N\n"
           "  -i FILE ...  source FILE, then stay in the console\n"
           "  --secret-file FILE\n"
           "               prove this shared secret (mode 0600, at least 16 bytes) to daemons\n"
           "               started with --secret-file; the same as ASN_SECRET_FILE=FILE\n"
           "  --help       show this text\n"
           "  --version    show the version\n"
           "\n"
           "A script that must keep serving its agents after its last line ends with\n"
           "'vwait forever'. In the console Ctrl-C stops the running command, Ctrl-D exits.\n"
           "\n"
           "Environment:\n"
           "  ASNA_HISTORY     the console's history file (default ~/.asna_history; empty: none)\n"
           "  ASN_DAEMON       host:port of the daemon (default 127.0.0.1:9500); if none answers\n"
           "                   at an address on this machine, asna starts one there\n"
           "  ASN_LOG_DIR      where the daemon asna starts and its registries write their logs\n"
           "                   (default ./asn-logs)\n"
           "  ASN_SECRET_FILE  the shared secret's file, for daemons that ask for one\n"
           "\n"
           "When a registry's connection breaks, its agents reconnect through the daemon for\n"
           "up to ::asna::reconnect_seconds (30) and are registered again.\n";
}

}  // namespace asna
