#include "util/line_reader.h"

namespace swarm::util {

std::string LineReader::open(const std::string& path) {
  text_.clear();
  text_pos_ = 0;
  return in_.open(path);
}

bool LineReader::next(std::string* line, bool* terminated) {
  for (;;) {
    const size_t nl = text_.find('\n', text_pos_);
    if (nl != std::string::npos) {
      line->assign(text_, text_pos_, nl - text_pos_);
      text_pos_ = nl + 1;
      if (terminated) *terminated = true;
      return true;
    }
    text_.erase(0, text_pos_);
    text_pos_ = 0;
    if (!in_.fill(&text_)) break;
  }
  if (!in_.error().empty() || text_.empty()) return false;
  line->swap(text_);
  text_.clear();
  if (terminated) *terminated = false;
  return true;
}

}  // namespace swarm::util
