#include "common/io/run_folder.h"

#include "common/io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace psm::io {

namespace fs = std::filesystem;

namespace {

/// The files a run writes (replaced or removed when a run is put into an existing folder):
/// *.json, *.yaml, *.csv, *.vtu and error.txt. Others (a harness's log.txt) are left.
bool is_result_file(const fs::path& p);

/// The target without trailing separators ("out/" and "out" are one folder).
std::string clean(const std::string& target) {
  fs::path t = fs::path(target).lexically_normal();
  if (t.filename().empty() && t.has_parent_path() && t != t.root_path()) t = t.parent_path();
  return t.string();
}

fs::path lock_path(const std::string& target) {
  const fs::path t(clean(target));
  fs::path name(".");
  name += t.filename();
  name += ".lock";
  return t.parent_path() / name;
}

} // namespace

FolderLock::FolderLock(const std::string& target) {
  const fs::path lock = lock_path(target);
  std::error_code ec;
  if (!lock.parent_path().empty()) fs::create_directories(lock.parent_path(), ec);
  if (ec)
    throw OutputError("--out " + target + ": cannot create the folder " +
                      lock.parent_path().string() + ": " + ec.message());
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputError("--out " + target + ": cannot write into " + lock.parent_path().string() +
                      " (" + std::strerror(errno) + "); expected a writable folder");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw OutputError("--out " + target + ": another run is writing into this folder (its lock " +
                      lock.string() + " is held); wait for it, or choose another --out");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_); // releases the lock
}

void prepare_folder(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputError("--out " + dir + ": exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("--out " + dir + ": cannot create it: " + ec.message());
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw OutputError("--out " + dir + ": cannot write into it (" + std::strerror(errno) + ")");
}

RunFolder::RunFolder(std::string target)
    : target_(clean(target)), tmp_(target_ + ".tmp-" + std::to_string(::getpid())), lock_(target_) {
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw OutputError("--out " + target_ + ": exists and is not a directory");
  fs::remove_all(tmp_, ec);
  if (!fs::create_directory(tmp_, ec) || ec)
    throw OutputError("--out " + target_ + ": cannot create the folder " + tmp_ + ": " +
                      (ec ? ec.message() : std::string("it exists")));
  const std::string probe = tmp_ + "/.writable";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    fs::remove_all(tmp_, ec);
    throw OutputError("--out " + target_ + ": cannot write into it (" + why + ")");
  }
  ::close(fd);
  fs::remove(probe, ec);
}

RunFolder::~RunFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

namespace {

bool is_result_file(const fs::path& p) {
  const std::string ext = p.extension().string();
  return p.filename() == "error.txt" || ext == ".json" || ext == ".yaml" || ext == ".csv" ||
         ext == ".vtu";
}

} // namespace

void RunFolder::commit() {
  std::error_code ec;
  if (!fs::exists(target_, ec)) {
    fs::rename(tmp_, target_, ec);
    if (ec)
      throw std::runtime_error("cannot rename '" + tmp_ + "' to '" + target_ +
                               "': " + ec.message());
    committed_ = true;
    return;
  }
  // An existing folder (it may hold files of others, e.g. the harness's log.txt): its summary
  // goes first, then its other result files; the new files move in, the summary last. Killed
  // in between, the folder has no summary.json: recognisably incomplete.
  fs::remove(fs::path(target_) / "summary.json", ec);
  for (const auto& entry : fs::directory_iterator(target_, ec))
    if (entry.is_regular_file() && is_result_file(entry.path())) fs::remove(entry.path(), ec);
  const auto move = [&](const fs::path& from) {
    fs::rename(from, fs::path(target_) / from.filename(), ec);
    if (ec)
      throw std::runtime_error("cannot move '" + from.string() + "' into '" + target_ +
                               "': " + ec.message());
  };
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(tmp_))
    if (entry.path().filename() != "summary.json") files.push_back(entry.path());
  for (const fs::path& f : files)
    move(f);
  if (fs::exists(fs::path(tmp_) / "summary.json")) move(fs::path(tmp_) / "summary.json");
  fs::remove_all(tmp_, ec);
  committed_ = true;
}

void RunFolder::fail(Summary summary, const std::string& error) {
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  fs::create_directory(tmp_, ec);
  summary.set("status", std::string("failed"));
  summary.set("error", error);
  write_file_atomic(tmp_ + "/summary.json", summary.to_json());
  commit();
}

} // namespace psm::io
