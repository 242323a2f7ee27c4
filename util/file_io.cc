#include "util/file_io.h"

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarm::util {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCheckedMagic = "swarm-checked 1 ";

std::string fnv1a64_hex(const std::string& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace

std::string input_file_problem(const std::string& path, uint64_t max_bytes, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "no such file";
  if (ec) return "cannot read: " + ec.message();
  if (st.type() == fs::file_type::directory) return "is a folder, not " + what;
  if (st.type() != fs::file_type::regular) return "is not a regular file (a device, pipe or socket?)";
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    return "is " + std::to_string(size) + " bytes; " + what + " may hold at most " + std::to_string(max_bytes);
  }
  return "";
}

std::string read_input_file(const std::string& path, uint64_t max_bytes, const std::string& what, std::string* out) {
  if (auto why = input_file_problem(path, max_bytes, what); !why.empty()) return why;
  if (!read_file(path, out)) return "cannot read";
  return "";
}

bool read_file(const std::string& path, std::string* out) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  *out = ss.str();
  return true;
}

std::string check_writable_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return dir + ": cannot create folder: " + ec.message();
  const fs::path probe = fs::path(dir) / (".write-probe-" + std::to_string(::getpid()));
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (f == nullptr) return dir + ": cannot write there: " + std::strerror(errno);
  std::fclose(f);
  fs::remove(probe, ec);
  return "";
}

std::string write_file_atomically(const std::string& dir, const std::string& name,
                                  const std::string& content) {
  const fs::path final_path = fs::path(dir) / name;
  const fs::path tmp = fs::path(dir) / (name + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return tmp.string() + ": cannot write";
    out << content;
    out.flush();
    if (!out) return tmp.string() + ": write failed";
  }
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) return final_path.string() + ": cannot rename: " + ec.message();
  return "";
}

std::string write_checked_file_atomically(const std::string& dir, const std::string& name,
                                          const std::string& payload) {
  return write_file_atomically(dir, name, kCheckedMagic + fnv1a64_hex(payload) + "\n" + payload);
}

std::string read_checked_file(const std::string& path, std::string* payload) {
  std::string bytes;
  if (!read_file(path, &bytes)) return path + ": cannot read";
  const std::string magic = kCheckedMagic;
  const size_t header = magic.size() + 16 + 1;
  if (bytes.size() < header || bytes.compare(0, magic.size(), magic) != 0 || bytes[header - 1] != '\n') {
    return path + ": has no checksum (damaged, or written before checkpoints had one); delete it "
                  "to start over";
  }
  const std::string want = bytes.substr(magic.size(), 16);
  std::string body = bytes.substr(header);
  if (fnv1a64_hex(body) != want) {
    return path + ": its checksum does not match: the file is damaged; delete it to start over";
  }
  *payload = std::move(body);
  return "";
}

}  // namespace swarm::util
