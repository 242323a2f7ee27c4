#include "monitor/view_file.h"

#include <google/protobuf/io/coded_stream.h>

#include <filesystem>

namespace swarm::monitor {
namespace fs = std::filesystem;
namespace {

// A record larger than this is no record of ours (a 50-robot frame is
// about 3 kB): the file is damaged.
constexpr uint32_t kMaxRecord = 64u << 20;

template <class Field, class T>
void put(Field* f, const T& v) {
  f->Add(v);
}

}  // namespace

void save_shape(const ArenaShape& s, proto::ViewShape* out) {
  out->set_width(s.width);
  out->set_height(s.height);
  out->clear_boxes();
  for (const auto& b : s.boxes) out->mutable_boxes()->Add(b.begin(), b.end());
  out->clear_walls();
  for (const auto& w : s.walls) out->mutable_walls()->Add(w.begin(), w.end());
  out->set_robot_diameter(s.robot_diameter);
  out->set_plant_radius(s.plant_radius);
  out->set_proximity_range(s.proximity_range);
  out->set_plant_ray_range(s.plant_ray_range);
  out->set_smell_range(s.smell_range);
}

ArenaShape load_shape(const proto::ViewShape& in) {
  ArenaShape s;
  s.width = in.width();
  s.height = in.height();
  for (int i = 0; i + 3 < in.boxes_size(); i += 4) {
    s.boxes.push_back({in.boxes(i), in.boxes(i + 1), in.boxes(i + 2), in.boxes(i + 3)});
  }
  for (int i = 0; i + 3 < in.walls_size(); i += 4) {
    s.walls.push_back({in.walls(i), in.walls(i + 1), in.walls(i + 2), in.walls(i + 3)});
  }
  s.robot_diameter = in.robot_diameter();
  s.plant_radius = in.plant_radius();
  s.proximity_range = in.proximity_range();
  s.plant_ray_range = in.plant_ray_range();
  s.smell_range = in.smell_range();
  return s;
}

void save_view(const ArenaView& v, proto::ViewFrame* out) {
  out->Clear();
  out->set_tick(v.tick);
  out->set_season(v.season);
  for (const BodyInView& b : v.bodies) {
    put(out->mutable_x(), b.x);
    put(out->mutable_y(), b.y);
    put(out->mutable_heading(), b.heading);
    put(out->mutable_left(), b.left);
    put(out->mutable_right(), b.right);
    put(out->mutable_collided(), b.collided);
    put(out->mutable_collisions(), b.collisions);
    put(out->mutable_plants_eaten(), b.plants_eaten);
  }
  for (const auto& p : v.plants) out->mutable_plants()->Add(p.begin(), p.end());
  for (const MindInView& m : v.minds) {
    put(out->mutable_tau(), m.tau);
    put(out->mutable_evaluation_ticks(), m.evaluation_ticks);
    put(out->mutable_evaluation_plants(), m.evaluation_plants);
    put(out->mutable_fitness(), m.fitness);
    put(out->mutable_sigma(), m.sigma);
    put(out->mutable_genome_id(), m.genome_id);
    put(out->mutable_lineage(), m.lineage);
  }
}

ArenaView load_view(const proto::ViewFrame& in, const ArenaShape& shape) {
  ArenaView v;
  v.tick = in.tick();
  v.season = in.season();
  v.shape = shape;
  v.bodies.resize(in.x_size());
  for (int i = 0; i < in.x_size(); ++i) {
    v.bodies[i] = {in.x(i),         in.y(i),          in.heading(i),      in.left(i),
                   in.right(i),     in.collided(i),   in.collisions(i),   in.plants_eaten(i)};
  }
  for (int i = 0; i + 1 < in.plants_size(); i += 2) v.plants.push_back({in.plants(i), in.plants(i + 1)});
  v.minds.resize(in.tau_size());
  for (int i = 0; i < in.tau_size(); ++i) {
    v.minds[i] = {in.tau(i),     in.evaluation_ticks(i), in.evaluation_plants(i), in.fitness(i),
                  in.sigma(i),   in.genome_id(i),        in.lineage(i)};
  }
  return v;
}

std::string ViewWriter::open(const std::string& dir, util::Compression c, proto::ViewHeader header, bool resume,
                             uint64_t offset) {
  if (auto why = file_.open(dir + "/" + kViewFile, c, resume, offset, kViewZstdLevel); !why.empty()) return why;
  if (resume) return "";
  header.set_format(kViewFormat);
  proto::ViewRecord r;
  *r.mutable_header() = std::move(header);
  write_record(r);
  file_.flush();  // a frame of its own: a file cut later still opens
  return "";
}

void ViewWriter::write(const ArenaView& v) {
  save_view(v, record_.mutable_frame());
  write_record(record_);
}

void ViewWriter::write_record(const proto::ViewRecord& r) {
  const size_t n = r.ByteSizeLong();
  bytes_.resize(google::protobuf::io::CodedOutputStream::VarintSize32(static_cast<uint32_t>(n)) + n);
  auto* p = reinterpret_cast<uint8_t*>(bytes_.data());
  p = google::protobuf::io::CodedOutputStream::WriteVarint32ToArray(static_cast<uint32_t>(n), p);
  r.SerializeWithCachedSizesToArray(p);
  file_.write(bytes_);
}

bool ViewReader::need(size_t n) {
  while (buf_.size() - pos_ < n) {
    if (pos_ > (1u << 20)) {  // keep the buffer small: drop what was read
      buf_.erase(0, pos_);
      pos_ = 0;
    }
    if (!in_.fill(&buf_)) return false;
  }
  return true;
}

bool ViewReader::next_record(proto::ViewRecord* out, std::string* why) {
  why->clear();
  if (!need(1)) {
    if (!in_.error().empty()) *why = in_.error();
    return false;
  }
  uint32_t n = 0;
  int shift = 0;
  for (;;) {
    if (!need(1) || shift > 28) {
      *why = in_.error().empty() ? "cut short inside a record's length" : in_.error();
      return false;
    }
    const auto byte = static_cast<uint8_t>(buf_[pos_++]);
    n |= static_cast<uint32_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) break;
    shift += 7;
  }
  if (n > kMaxRecord) {
    *why = "a record of " + std::to_string(n) + " bytes: damaged, or not a view file";
    return false;
  }
  if (!need(n)) {
    *why = in_.error().empty() ? "cut short inside a record (a run stopped while writing leaves this; "
                                 "--resume cuts it off)"
                               : in_.error();
    return false;
  }
  const bool ok = out->ParseFromArray(buf_.data() + pos_, static_cast<int>(n));
  pos_ += n;
  if (!ok) *why = "a record that does not parse: damaged, or not a view file";
  return ok;
}

std::string ViewReader::open(const std::string& path) {
  std::string p = path;
  std::error_code ec;
  if (fs::is_directory(p, ec)) p += std::string("/") + kViewFile;
  if (p.size() > 4 && p.compare(p.size() - 4, 4, ".zst") == 0) p.resize(p.size() - 4);
  if (auto why = in_.open(p); !why.empty()) return why;
  buf_.clear();
  pos_ = 0;
  frames_ = 0;
  proto::ViewRecord r;
  std::string why;
  if (!next_record(&r, &why) || !r.has_header()) {
    return in_.path() + ": not a swarm view file (" + (why.empty() ? "no header" : why) + ")";
  }
  if (r.header().format() != kViewFormat) {
    return in_.path() + ": format '" + r.header().format() + "', expected '" + kViewFormat + "'";
  }
  header_ = r.header();
  shape_ = load_shape(header_.shape());
  return "";
}

bool ViewReader::next(ArenaView* out, std::string* why) {
  proto::ViewRecord r;
  ++frames_;
  const std::string where = in_.path() + ": frame " + std::to_string(frames_) + ": ";
  if (!next_record(&r, why)) {
    if (!why->empty()) *why = where + *why;
    return false;
  }
  if (!r.has_frame()) {
    *why = where + "not a frame (a second header?)";
    return false;
  }
  const proto::ViewFrame& f = r.frame();
  const int n = f.x_size();
  const bool bodies = f.y_size() == n && f.heading_size() == n && f.left_size() == n && f.right_size() == n &&
                      f.collided_size() == n && f.collisions_size() == n && f.plants_eaten_size() == n;
  const int m = f.tau_size();
  const bool minds = (m == 0 || m == n) && f.evaluation_ticks_size() == m && f.evaluation_plants_size() == m &&
                     f.fitness_size() == m && f.sigma_size() == m && f.genome_id_size() == m && f.lineage_size() == m;
  if (!bodies || !minds || f.plants_size() % 2 != 0 || static_cast<uint32_t>(n) > header_.robots()) {
    *why = where + "its columns do not fit together or the header's " + std::to_string(header_.robots()) + " robots";
    return false;
  }
  *out = load_view(f, shape_);
  return true;
}

}  // namespace swarm::monitor
