#include "cli/cli_args.hpp"

#include <cstdlib>
#include <stdexcept>

namespace catenaria::cli {

Args parseArgs(int argc, char** argv, int first, const std::set<std::string>& flags,
               const std::set<std::string>& options) {
    Args a;
    for (int i = first; i < argc; ++i) {
        const std::string s = argv[i];
        if (s.rfind("--", 0) == 0) {
            if (flags.count(s)) {
                a.flags.insert(s);
            } else if (options.count(s)) {
                if (i + 1 >= argc)
                    throw UsageError("option " + s + " needs a value");
                a.options[s] = argv[++i];
            } else {
                throw UsageError("unknown option " + s);
            }
        } else {
            a.positional.push_back(s);
        }
    }
    return a;
}

double parseNumber(const std::string& text, const std::string& option) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0')
        throw UsageError(option + " must be a number, got \"" + text + "\"");
    return v;
}

}  // namespace catenaria::cli
