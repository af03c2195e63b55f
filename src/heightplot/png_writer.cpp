#include "png_writer.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace fixpipe::heightplot {
namespace {

void append_bytes(void *context, void *data, int size) {
    auto *out = static_cast<std::vector<unsigned char> *>(context);
    const auto *bytes = static_cast<const unsigned char *>(data);
    out->insert(out->end(), bytes, bytes + size);
}

std::string errno_text() { return std::strerror(errno); }

// Creates a new, unique file next to path (same folder, so that rename() is atomic) with the usual
// permissions (0666 less the umask). Returns its descriptor and sets tmp_path.
int create_temporary(const std::string &path, std::string &tmp_path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path dest(path);
    const std::filesystem::path dir = dest.has_parent_path() ? dest.parent_path() : std::filesystem::path(".");
    for (int attempt = 0; attempt < 100; ++attempt) {
        // Built by appending: GCC 12 gives a false -Wrestrict for "literal" + std::string here.
        std::string name(".");
        name.append(dest.filename().string()).append(".tmp.").append(std::to_string(getpid()));
        name.append(".").append(std::to_string(counter.fetch_add(1)));
        tmp_path = (dir / name).string();
        const int fd = ::open(tmp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0)
            return fd;
        if (errno != EEXIST)
            throw std::runtime_error(path + ": cannot create a temporary file in '" + dir.string() +
                                     "': " + errno_text());
    }
    throw std::runtime_error(path + ": cannot find a free temporary file name in '" + dir.string() + "'");
}

} // namespace

void write_png_atomically(const Image &image, const std::string &path, bool keep_alpha) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
        throw std::runtime_error(path + ": internal error: inconsistent image size");

    const int channels = keep_alpha ? 4 : 3;
    std::vector<unsigned char> rgb(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                                   static_cast<std::size_t>(channels));
    for (std::size_t p = 0, n = rgb.size() / channels; p < n; ++p)
        for (std::size_t c = 0; c < static_cast<std::size_t>(channels); ++c)
            rgb[p * channels + c] = image.rgba[p * 4 + c];

    std::vector<unsigned char> png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, channels, rgb.data(),
                                image.width * channels))
        throw std::runtime_error(path + ": PNG encoding failed");

    std::string tmp_path;
    const int fd = create_temporary(path, tmp_path);
    auto fail = [&](const std::string &what) {
        const std::string reason = errno_text();
        ::close(fd);
        ::unlink(tmp_path.c_str());
        throw std::runtime_error(path + ": " + what + ": " + reason);
    };
    std::size_t done = 0;
    while (done < png.size()) {
        const ssize_t n = ::write(fd, png.data() + done, png.size() - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fail("write failed");
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0)
        fail("fsync failed");
    if (::close(fd) != 0) {
        const std::string reason = errno_text();
        ::unlink(tmp_path.c_str());
        throw std::runtime_error(path + ": close failed: " + reason);
    }
    if (std::rename(tmp_path.c_str(), path.c_str()) != 0) {
        const std::string reason = errno_text();
        ::unlink(tmp_path.c_str());
        throw std::runtime_error(path + ": cannot rename the temporary file into place: " + reason);
    }
}

} // namespace fixpipe::heightplot
