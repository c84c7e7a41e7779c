#include "tcc/support/file_system.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace tcc {

namespace fs = std::filesystem;

ReadResult RealFileSystem::ReadFile(const std::string& path) const {
  ReadResult r;
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    r.status = ReadResult::kNotFound;
    r.error = "no such file or directory";
    return r;
  }
  if (fs::is_directory(st)) {
    r.status = ReadResult::kIsDirectory;
    r.error = "is a directory";
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.status = ReadResult::kError;
    r.error = std::strerror(errno);
    return r;
  }
  // A regular file is read in one piece into a string of its size: a stream copy grows its
  // buffer by doubling and copies it again (a 0.9 MB STN touched 490 fresh pages that way, 237
  // now). The copy below then finds nothing left; pipes, and whatever a file gained meanwhile,
  // take it.
  std::error_code size_error;
  uintmax_t size = fs::is_regular_file(st) ? fs::file_size(path, size_error) : 0;
  if (!size_error && size > 0 && size <= r.contents.max_size()) {
    r.contents.resize(static_cast<size_t>(size));
    in.read(r.contents.data(), static_cast<std::streamsize>(size));
    r.contents.resize(static_cast<size_t>(in.gcount()));
    in.clear(in.rdstate() & std::ios::badbit);  // a file that shrank meanwhile ends early
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    r.status = ReadResult::kError;
    r.error = "read error";
    r.contents.clear();
    return r;
  }
  r.status = ReadResult::kOk;
  r.contents += std::move(buf).str();
  return r;
}

bool RealFileSystem::Exists(const std::string& path) const {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string RealFileSystem::Canonical(const std::string& path) const {
  std::error_code ec;
  fs::path p = fs::canonical(path, ec);
  return ec ? std::string() : p.string();
}

void InMemoryFileSystem::Add(const std::string& path, std::string contents) {
  files_[fs::path(path).lexically_normal().generic_string()] = std::move(contents);
}

ReadResult InMemoryFileSystem::ReadFile(const std::string& path) const {
  ReadResult r;
  auto it = files_.find(fs::path(path).lexically_normal().generic_string());
  if (it == files_.end()) {
    r.status = ReadResult::kNotFound;
    r.error = "no such file or directory";
    return r;
  }
  r.status = ReadResult::kOk;
  r.contents = it->second;
  return r;
}

bool InMemoryFileSystem::Exists(const std::string& path) const {
  return files_.count(fs::path(path).lexically_normal().generic_string()) > 0;
}

std::string InMemoryFileSystem::Canonical(const std::string& path) const {
  std::string p = fs::path(path).lexically_normal().generic_string();
  return files_.count(p) ? p : std::string();
}

std::string WriteFileAtomically(const std::string& path, const std::string& contents) {
  fs::path target(path);
  fs::path dir = target.parent_path();
  std::string tmpl = (dir.empty() ? fs::path(".") : dir).string() + "/." +
                     target.filename().string() + ".tmp.XXXXXX";
  std::string buf = tmpl;
  int fd = mkstemp(buf.data());
  if (fd < 0)
    return std::string("cannot create a file in '") + dir.string() + "': " + std::strerror(errno);
  const char* p = contents.data();
  size_t left = contents.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(buf.c_str());
      return "cannot write '" + path + "': " + err;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::string err = std::strerror(errno);
    ::unlink(buf.c_str());
    return "cannot write '" + path + "': " + err;
  }
  ::chmod(buf.c_str(), 0644);
  if (std::rename(buf.c_str(), path.c_str()) != 0) {
    std::string err = std::strerror(errno);
    ::unlink(buf.c_str());
    return "cannot rename into '" + path + "': " + err;
  }
  return "";
}

}  // namespace tcc
