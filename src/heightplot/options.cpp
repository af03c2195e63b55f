#include "options.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <filesystem>
#include <ostream>

namespace heightplot {
namespace {

std::optional<int> parse_side(std::string_view text) {
    if (text.empty() || text.size() > 5)
        return std::nullopt;
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < 1 || value > max_image_side)
        return std::nullopt;
    return value;
}

} // namespace

std::optional<std::pair<int, int>> parse_size(const std::string &text) {
    const auto x = text.find('x');
    if (x == std::string::npos)
        return std::nullopt;
    const auto w = parse_side(std::string_view(text).substr(0, x));
    const auto h = parse_side(std::string_view(text).substr(x + 1));
    if (!w || !h)
        return std::nullopt;
    return std::pair{*w, *h};
}

ParseOutcome parse_command_line(int argc, const char *const *argv, std::ostream &out, std::ostream &err) {
    const std::string program =
        argc > 0 && argv[0] ? std::filesystem::path(argv[0]).filename().string() : std::string("heightplot");

    CLI::App app("Renders the height plot of z = exp(-(x^2 + y^2)) on [-1,1]^2 (the book's Figure 2.1) "
                 "to a PNG file, through the OpenGL 1.x C API.",
                 program);
    Options options;
    std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
    app.add_option("-o,--output", options.output, "PNG file to write (replaced atomically)")->required();
    app.add_option("--size", size, "Image size in pixels, WxH (each 1.." + std::to_string(max_image_side) + ")")
        ->capture_default_str();

    try {
        app.parse(argc, argv);
        const auto wh = parse_size(size);
        if (!wh)
            throw CLI::ValidationError("--size", "expected WxH with 1 <= W, H <= " +
                                                     std::to_string(max_image_side) + ", got '" + size + "'");
        options.width = wh->first;
        options.height = wh->second;
        if (options.output.empty())
            throw CLI::ValidationError("--output", "the file name is empty");
    } catch (const CLI::CallForHelp &e) {
        app.exit(e, out, err);
        return {std::nullopt, 0};
    } catch (const CLI::ParseError &e) {
        err << program << ": " << e.what() << "\nRun '" << program << " --help' for the options.\n";
        return {std::nullopt, 2};
    }
    return {options, 0};
}

} // namespace heightplot
