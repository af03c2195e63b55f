// Fuzz targets data_csv, data_pgm, data_png, data_npy: one heightplot loader each (docs/robustness.md
// "Fuzzing"). The input is written to a temporary file (one per process, reused) and loaded with
// fixpipe::heightplot::load_data, the --data FILE path; a Dataset that loads must satisfy the limits
// of include/fixpipe/heightplot.hpp. PGM and PNG inputs also go through load_texture (--texture FILE).
//
// load_data recognises the format from the first bytes, so each target makes sure its format is
// chosen: data_pgm prepends "P5\n" unless the input starts with "P2" or "P5" and white space,
// data_png prepends the 8-byte PNG signature and data_npy the 6 bytes "\x93NUMPY" unless the input
// already starts with them (the seeds are whole files); data_csv passes the input unchanged.
// The last input byte chooses the NaN policy (odd: skip, even: error).
#include <fixpipe/heightplot.hpp>
#include <loaders.hpp>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <unistd.h>

#if !defined(FIXPIPE_FUZZ_FORMAT_CSV) && !defined(FIXPIPE_FUZZ_FORMAT_PGM) && !defined(FIXPIPE_FUZZ_FORMAT_PNG) && \
    !defined(FIXPIPE_FUZZ_FORMAT_NPY)
#error "define one of FIXPIPE_FUZZ_FORMAT_CSV, _PGM, _PNG, _NPY"
#endif

namespace {

namespace hp = fixpipe::heightplot;

const std::string& temp_path() {
    static const std::string path = [] {
        const char* dir = std::getenv("TMPDIR");
        std::string p = std::string(dir && *dir ? dir : "/tmp") + "/fixpipe-fuzz-data-" + std::to_string(getpid());
        std::atexit([] { std::remove(temp_path().c_str()); });
        return p;
    }();
    return path;
}

[[maybe_unused]] bool starts_with(const std::uint8_t* data, std::size_t size, const char* prefix, std::size_t n) {
    return size >= n && std::equal(prefix, prefix + n, reinterpret_cast<const char*>(data));
}

std::string contents(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
#if defined(FIXPIPE_FUZZ_FORMAT_PGM)
    if (size >= 3 && data[0] == 'P' && (data[1] == '2' || data[1] == '5') && std::isspace(data[2])) return input;
    return "P5\n" + input;
#elif defined(FIXPIPE_FUZZ_FORMAT_PNG)
    static const char signature[] = "\x89PNG\r\n\x1a\n";
    if (starts_with(data, size, signature, 8)) return input;
    return std::string(signature, 8) + input;
#elif defined(FIXPIPE_FUZZ_FORMAT_NPY)
    if (starts_with(data, size, "\x93NUMPY", 6)) return input;
    return std::string("\x93NUMPY", 6) + input;
#else
    return input;
#endif
}

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "data loader invariant violated: %s\n", what);
    std::abort();
}

void check(const hp::Dataset& d) {
    const long long nx = d.nx(), ny = d.ny();
    if (nx < 2 || ny < 2) broken("fewer than 2 samples along an axis");
    if (nx > hp::max_samples_per_axis || ny > hp::max_samples_per_axis || nx * ny > hp::max_samples_total)
        broken("more samples than the Dataset limits");
    if (d.values().size() != static_cast<std::size_t>(nx * ny)) broken("values do not match nx * ny");
    for (int i = 1; i < nx; ++i)
        if (!(d.x(i - 1) < d.x(i))) broken("x positions not strictly increasing");
    for (int j = 1; j < ny; ++j)
        if (!(d.y(j - 1) < d.y(j))) broken("y positions not strictly increasing");
    (void)d.bounds(true);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes = contents(data, size);
    {
        std::FILE* f = std::fopen(temp_path().c_str(), "wb");
        if (!f) {
            std::perror(temp_path().c_str());
            std::abort();
        }
        if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) std::abort();
        std::fclose(f);
    }
    const hp::NanPolicy nan = size > 0 && (data[size - 1] & 1) ? hp::NanPolicy::skip : hp::NanPolicy::error;
    try {
        check(hp::load_data(temp_path(), hp::Domain{}, nan));
    } catch (const std::runtime_error&) {
        // a rejected file: the expected outcome for most inputs
    }
#if defined(FIXPIPE_FUZZ_FORMAT_PGM) || defined(FIXPIPE_FUZZ_FORMAT_PNG)
    try {
        const hp::LuminanceTexture t = hp::load_texture(temp_path());
        if (static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height) != t.texels.size())
            broken("texture size does not match its texels");
    } catch (const std::runtime_error&) {
    }
#endif
    return 0;
}
