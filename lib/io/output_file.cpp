// Atomic file writes and whole-file reads.
#include "io/output_file.hpp"
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <thread>
#include <unistd.h>
#include "core/error.hpp"
#include "core/signals.hpp"

namespace sizetopo::io {

namespace {
std::string directory_of(const std::string& target) {
    const auto parent = std::filesystem::path(target).parent_path();
    return parent.empty() ? "." : parent.string();
}
void write_all(int fd, std::string_view bytes, const std::string& name) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            io_error(name, std::string("write failed: ") + std::strerror(errno));
        }
        done += size_t(n);
    }
}
}  // namespace

void check_writable(const std::string& target) {
    if (target == "-") return;
    const std::string dir = directory_of(target);
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) io_error(target, "output directory '" + dir + "' does not exist");
    if (::access(dir.c_str(), W_OK) != 0) io_error(target, "output directory '" + dir + "' is not writable");
}

void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
    int to_stdout = 0;
    std::string names;
    for (std::size_t k = 0; k < outputs.size(); ++k) {
        to_stdout += outputs[k].second == "-";
        names += (k == 0 ? "" : k + 1 == outputs.size() ? (outputs.size() == 2 ? " and " : ", and ") : ", ") + outputs[k].first;
    }
    if (to_stdout > 1) usage_error("only one of " + names + " can be - (stdout)");
    for (const auto& [option, target] : outputs)
        if (!target.empty()) check_writable(target);
}

void write_output(const std::string& target, std::string_view bytes) {
    if (target == "-") {
        write_all(STDOUT_FILENO, bytes, "stdout");
        return;
    }
    // A device or FIFO (e.g. -o /dev/null) is written in place: renaming a temporary over it
    // would replace the device node with a regular file.
    struct stat st;
    if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
        const int fd = ::open(target.c_str(), O_WRONLY);
        if (fd < 0) io_error(target, std::string("cannot open: ") + std::strerror(errno));
        write_all(fd, bytes, target);
        ::close(fd);
        return;
    }
    check_writable(target);
    const std::string tmp = target + ".tmp." + std::to_string(::getpid());
    signals::install();
    signals::register_temporary(tmp);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) {
        signals::unregister_temporary(tmp);
        io_error(target, std::string("cannot create temporary file: ") + std::strerror(errno));
    }
    try {
        write_all(fd, bytes, target);
        // Test hook: widen the window in which a signal finds only the temporary (tests/tools/io.sh).
        if (const char* d = std::getenv("SIZETOPO_TEST_WRITE_DELAY_MS"))
            std::this_thread::sleep_for(std::chrono::milliseconds(std::atoi(d)));
        if (::close(fd) != 0) io_error(target, std::string("close failed: ") + std::strerror(errno));
    } catch (...) {
        ::unlink(tmp.c_str());
        signals::unregister_temporary(tmp);
        throw;
    }
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        signals::unregister_temporary(tmp);
        io_error(target, std::string("cannot rename temporary into place: ") + std::strerror(e));
    }
    signals::unregister_temporary(tmp);
}

OutputStream::OutputStream(const std::string& target) : target_(target) {
    if (target == "-") {
        fd_ = STDOUT_FILENO;
        return;
    }
    check_writable(target);
    temporary_ = target + ".tmp." + std::to_string(::getpid());
    signals::install();
    signals::register_temporary(temporary_);
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd_ < 0) {
        signals::unregister_temporary(temporary_);
        io_error(target, std::string("cannot create temporary file: ") + std::strerror(errno));
    }
}

OutputStream::~OutputStream() {
    if (temporary_.empty() || fd_ < 0) return;
    ::close(fd_);
    ::unlink(temporary_.c_str());
    signals::unregister_temporary(temporary_);
}

void OutputStream::write(std::string_view bytes) {
    if (fd_ < 0) internal_error(target_ + ": written after commit");
    write_all(fd_, bytes, target_);
}

void OutputStream::commit() {
    if (temporary_.empty()) return;  // stdout
    if (fd_ < 0) return;
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        const int e = errno;
        ::unlink(temporary_.c_str());
        signals::unregister_temporary(temporary_);
        io_error(target_, std::string("close failed: ") + std::strerror(e));
    }
    if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
        const int e = errno;
        ::unlink(temporary_.c_str());
        signals::unregister_temporary(temporary_);
        io_error(target_, std::string("cannot rename temporary into place: ") + std::strerror(e));
    }
    signals::unregister_temporary(temporary_);
}

std::string read_input(const std::string& path) {
    if (path == "-") {
        std::ostringstream s;
        s << std::cin.rdbuf();
        return s.str();
    }
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) io_error(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) io_error(path, "is a directory, expected a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) io_error(path, std::string("cannot open: ") + std::strerror(errno));
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string replace_extension(const std::string& target, const std::string& extension) {
    return std::filesystem::path(target).replace_extension(extension).string();
}

}  // namespace sizetopo::io
