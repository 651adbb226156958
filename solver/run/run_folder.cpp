#include "run/run_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/json.hpp"
#include "io/text_file.hpp"
#include "io/input_error.hpp"

namespace dem2d {

namespace fs = std::filesystem;

namespace {

const char* const kLock = "run.lock";
const char* const kManifest = "run.json";

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool ends_with(const std::string& s, const char* p) {
  const std::size_t n = std::strlen(p);
  return s.size() >= n && s.compare(s.size() - n, n, p) == 0;
}

// The names dem2d writes into an output folder (run_to_folder.hpp lists them).
bool is_output(const fs::directory_entry& e) {
  const std::string n = e.path().filename().string();
  if (e.is_directory()) return n == "vtk";
  for (const char* exact : {kManifest, "summary.json", "timeseries.csv", "checkpoint.bin", "breakage_events.csv", ".dem2d_write_probe"})
    if (n == exact) return true;
  for (const char* prefix : {"state_", "clusters_", "layers_", "contacts_"})
    if (starts_with(n, prefix) && (ends_with(n, ".csv") || ends_with(n, ".toml"))) return true;
  return ends_with(n, ".pvd") || ends_with(n, ".tmp") || ends_with(n, ".staged");
}

std::vector<fs::path> outputs_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (is_output(e)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_small(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return s.substr(0, 1 << 16);
}

// The string value of "key" in a run.json written by write_manifest (one field per line).
std::string manifest_field(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": \"";
  const std::size_t a = json.find(tag);
  if (a == std::string::npos) return "";
  const std::size_t b = json.find('"', a + tag.size());
  return b == std::string::npos ? "" : json.substr(a + tag.size(), b - a - tag.size());
}

// `inner` is `outer` or lies under it (both made absolute, symbolic links resolved).
bool lies_in(const fs::path& inner, const fs::path& outer) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(inner, ec), b = fs::weakly_canonical(outer, ec);
  auto i = a.begin(), j = b.begin();
  for (; j != b.end(); ++i, ++j)
    if (i == a.end() || *i != *j) return false;
  return true;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

// The lock: created exclusively, holding our PID. Returns the PID of a live holder, or 0 once ours.
long try_lock(const std::string& path) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
      const bool ok = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
      ::close(fd);
      if (!ok) throw std::runtime_error("cannot write the lock file " + path + ": " + std::strerror(errno));
      return 0;
    }
    if (errno != EEXIST) throw std::runtime_error("cannot create the lock file " + path + ": " + std::strerror(errno));
    const long holder = std::atol(read_small(path).c_str());
    if (holder > 0 && (::kill(static_cast<pid_t>(holder), 0) == 0 || errno == EPERM)) return holder;
    ::unlink(path.c_str());  // left by a process that is gone: take it over
  }
  throw std::runtime_error("cannot take over the stale lock file " + path);
}

}  // namespace

RunFolder::RunFolder(const std::string& dir, const std::string& scene_file, const std::vector<InputHash>& inputs, FolderMode mode)
    : dir_(dir), scene_(scene_file), started_(utc_now()), inputs_(inputs) {
  auto refuse = [&](const std::string& why) { return InputError(dir, 0, "", why); };
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw refuse("cannot create the output folder: " + ec.message());
  try {
    write_file_atomic(path(".dem2d_write_probe"), "probe\n");
  } catch (const std::exception& e) {
    throw refuse(std::string("the output folder is not writable: ") + e.what());
  }
  fs::remove(path(".dem2d_write_probe"), ec);
  for (const InputHash& in : inputs)
    if (fs::exists(in.path) && lies_in(in.path, dir))  // (the --set overrides are no file: run/run_inputs.hpp)
      throw refuse("the output folder holds an input of the run (" + in.path + "), which its outputs could overwrite; choose another --out");
  const long holder = try_lock(path(kLock));
  if (holder) throw refuse("the output folder is in use by another dem2d run (PID " + std::to_string(holder) + ", lock file " + path(kLock) + ")");
  lock_ = path(kLock);
  const std::vector<fs::path> old = outputs_in(dir);
  if (!old.empty()) {
    const std::string manifest = fs::exists(path(kManifest)) ? read_small(path(kManifest)) : "";
    const bool has_checkpoint = fs::exists(path("checkpoint.bin"));
    const bool same_inputs = !manifest.empty() && manifest_field(manifest, "inputs_key") == inputs_key(inputs);
    if (mode == FolderMode::fresh || (mode == FolderMode::resume && !has_checkpoint && !same_inputs)) {
      const std::string owner = manifest.empty() ? "outputs without a run.json (an earlier dem2d or another program)"
                                                 : "the outputs of " + (same_inputs ? std::string("an earlier run of the same inputs") : "another run") + " (" +
                                                       manifest_field(manifest, "scene") + ", started " + manifest_field(manifest, "started_utc") +
                                                       ", status " + manifest_field(manifest, "status") + ")";
      ::unlink(lock_.c_str());
      lock_.clear();
      throw refuse("the output folder holds " + owner + "; give --overwrite to replace them" +
                   (same_inputs ? " or --resume to continue" : "") + ", or choose another --out");
    }
    // --overwrite, or --resume without a checkpoint of these inputs' run: start clean
    if (mode == FolderMode::overwrite || !has_checkpoint)
      for (const fs::path& p : old) fs::remove_all(p);
  }
}

void RunFolder::start() { write_manifest("running"); }

RunFolder::~RunFolder() {
  if (!lock_.empty()) ::unlink(lock_.c_str());
}

std::string RunFolder::path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

void RunFolder::note_written(const std::string& name) {
  if (std::find(written_.begin(), written_.end(), name) == written_.end()) written_.push_back(name);
}

void RunFolder::write(const std::string& name, const std::string& content) {
  write_file_atomic(path(name), content);
  note_written(name);
}

void RunFolder::stage(const std::string& name, const std::string& content) {
  write_file_atomic(path(name + ".staged"), content);
  staged_.push_back(name);
  note_written(name);
}

void RunFolder::commit(const std::string& status, const std::string& summary_json) {
  for (const std::string& name : staged_) {
    const std::string from = path(name + ".staged"), to = path(name);
    if (std::rename(from.c_str(), to.c_str()) != 0) throw std::runtime_error("cannot rename " + from + " to " + to + ": " + std::strerror(errno));
  }
  staged_.clear();
  write_manifest(status);
  write_file_atomic(path("summary.json"), summary_json);
}

void RunFolder::set_status(const std::string& status) { write_manifest(status); }

void RunFolder::write_manifest(const std::string& status) {
  Json j;
  j.begin_object();
  j.field("scene", scene_).field("inputs_key", inputs_key(inputs_));
  j.begin_array("inputs");
  for (const InputHash& h : inputs_) {
    char crc[16];
    std::snprintf(crc, sizeof crc, "%08x", h.crc32);
    j.begin_object().field("path", h.path).field("bytes", static_cast<long long>(h.bytes)).field("crc32", std::string(crc)).end_object();
  }
  j.end_array();
  j.field("started_utc", started_).field("pid", static_cast<long long>(::getpid())).field("status", status);
  j.end_object();
  write_file_atomic(path(kManifest), j.str());
}

}  // namespace dem2d
