// The command line of heightplot (CLI11). GL-free. Exit codes: 0 after --help, 2 for a usage error.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

namespace heightplot {

// OSMesa's largest buffer side (Mesa's OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT and fixpipe's limit).
inline constexpr int max_image_side = 16384;

struct Options {
    std::string output;      // -o / --output, required
    int width = 640;         // --size WxH
    int height = 480;
};

struct ParseOutcome {
    std::optional<Options> options; // set when the program should run
    int exit_code = 0;              // otherwise: exit with this code (0 help, 2 usage error)
};

// Parses argv. Help goes to out; usage errors go to err as "<program>: <what>" plus a hint.
ParseOutcome parse_command_line(int argc, const char *const *argv, std::ostream &out, std::ostream &err);

// Parses "WxH" (decimal, 1..max_image_side each); nullopt when malformed or out of range.
std::optional<std::pair<int, int>> parse_size(const std::string &text);

} // namespace heightplot
