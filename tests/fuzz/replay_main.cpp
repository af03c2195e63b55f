// The main of the fuzz-replay-* programs (docs/robustness.md "Fuzzing"): the fuzz target's
// LLVMFuzzerTestOneInput runs once on every regular file of the directories (or files) given on the
// command line, in name order; a missing directory is skipped (a target without regressions yet).
// Built in every configuration, with or without libFuzzer, so that the seeds and every finding's
// reproducer stay tests of the normal suite (ctest fuzz.replay.<target>, label fuzz).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

bool run_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "fuzz-replay: cannot read %s\n", path.c_str());
        return false;
    }
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "fuzz-replay: %s (%zu bytes)\n", path.c_str(), bytes.size());
    // A copy in a block of exactly the input's size, as libFuzzer passes it (ASan sees overreads).
    std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
    LLVMFuzzerTestOneInput(data.empty() ? nullptr : data.data(), data.size());
    return true;
}

} // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    int ran = 0;
    bool ok = true;
    for (int a = 1; a < argc; ++a) {
        const fs::path arg = argv[a];
        std::error_code ec;
        if (fs::is_directory(arg, ec)) {
            std::vector<fs::path> files;
            for (const auto& entry : fs::directory_iterator(arg, ec))
                if (entry.is_regular_file(ec)) files.push_back(entry.path());
            std::sort(files.begin(), files.end());
            for (const auto& f : files) {
                ok = run_file(f) && ok;
                ++ran;
            }
        } else if (fs::is_regular_file(arg, ec)) {
            ok = run_file(arg) && ok;
            ++ran;
        } else {
            std::fprintf(stderr, "fuzz-replay: %s does not exist, skipped\n", argv[a]);
        }
    }
    std::printf("fuzz-replay: %d input(s) replayed\n", ran);
    if (ran == 0) std::fprintf(stderr, "fuzz-replay: no inputs (the seed corpus should always be there)\n");
    return ok && ran > 0 ? 0 : 1;
}
