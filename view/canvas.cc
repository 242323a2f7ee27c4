#include "view/canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>

namespace swarm::view {
namespace {

constexpr double kFontPx = 12, kLinePx = 16, kPad = 6;

void set(cairo_t* cr, Rgb c, double alpha) { cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha); }

void finish(cairo_t* cr, const Style& st, double scale) {
  (void)scale;
  if (st.filled) {
    set(cr, st.fill, st.alpha);
    if (st.stroked) cairo_fill_preserve(cr); else cairo_fill(cr);
  }
  if (st.stroked) {
    set(cr, st.stroke, st.alpha);
    cairo_set_line_width(cr, st.line_px);
    const double dash[] = {4, 3};
    cairo_set_dash(cr, dash, st.dashed ? 2 : 0, 0);
    cairo_stroke(cr);
  }
}

void draw(cairo_t* cr, const Item& it, const Transform& t) {
  const auto& xy = it.xy;
  switch (it.kind) {
    case Item::Kind::kRect: {
      const Pixel a = t.to_pixel(xy[0], xy[1]), b = t.to_pixel(xy[2], xy[3]);
      cairo_rectangle(cr, std::min(a.x, b.x), std::min(a.y, b.y), std::abs(b.x - a.x), std::abs(b.y - a.y));
      break;
    }
    case Item::Kind::kLine:
    case Item::Kind::kPath: {
      for (size_t i = 0; i + 1 < xy.size(); i += 2) {
        const Pixel p = t.to_pixel(xy[i], xy[i + 1]);
        if (i == 0) cairo_move_to(cr, p.x, p.y); else cairo_line_to(cr, p.x, p.y);
      }
      break;
    }
    case Item::Kind::kDisc: {
      const Pixel c = t.to_pixel(xy[0], xy[1]);
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.x, c.y, std::max(1.0, it.radius * t.scale()), 0, 2 * M_PI);
      break;
    }
  }
  finish(cr, it.style, t.scale());
}

void text(cairo_t* cr, double x, double y, const std::string& s) {
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

void legend(cairo_t* cr, const Legend& l, double right, double top) {
  // Measured first: the legend is right-aligned.
  cairo_text_extents_t e;
  double w = 0;
  cairo_text_extents(cr, l.title.c_str(), &e);
  w += e.x_advance + kPad;
  for (const auto& entry : l.entries) {
    cairo_text_extents(cr, entry.label.c_str(), &e);
    w += 14 + e.x_advance + kPad;
  }
  double x = right - w, y = top + kLinePx;
  set(cr, kOutline, 1);
  text(cr, x, y, l.title);
  cairo_text_extents(cr, l.title.c_str(), &e);
  x += e.x_advance + kPad;
  for (const auto& entry : l.entries) {
    set(cr, entry.colour, 1);
    cairo_rectangle(cr, x, y - 10, 11, 11);
    cairo_fill(cr);
    x += 14;
    set(cr, kOutline, 1);
    text(cr, x, y, entry.label);
    cairo_text_extents(cr, entry.label.c_str(), &e);
    x += e.x_advance + kPad;
  }
}

}  // namespace

int footer_height(size_t lines) { return int(kPad * 2 + kLinePx * std::max<size_t>(lines, 1)); }

Canvas::Canvas(int width, int height)
    : width_(width),
      height_(height),
      surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)),
      cr_(cairo_create(surface_)) {}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::paint(const Scene& scene) {
  const int footer = footer_height(scene.caption.size());
  transform_ = Transform(scene.width, scene.height, width_, std::max(16, height_ - footer));
  cairo_t* cr = cr_;
  cairo_save(cr);
  set(cr, kBackground, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const auto& it : scene.items) draw(cr, it, transform_);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kFontPx);
  const double top = height_ - footer;
  set(cr, kOutline, 1);
  for (size_t i = 0; i < scene.caption.size(); ++i) text(cr, kPad, top + kPad + kLinePx * (i + 1) - 4, scene.caption[i]);
  legend(cr, scene.legend, width_ - kPad, top + kPad - 4);
  cairo_restore(cr);
  cairo_surface_flush(surface_);
}

const uint8_t* Canvas::pixels() {
  cairo_surface_flush(surface_);
  return cairo_image_surface_get_data(surface_);
}

int Canvas::stride() const { return cairo_image_surface_get_stride(surface_); }

Rgb Canvas::pixel(int x, int y) {
  const uint8_t* p = pixels() + size_t(y) * stride() + size_t(x) * 4;
  return {p[2], p[1], p[0]};  // opaque: no premultiplication to undo
}

std::string Canvas::write_png(const std::string& path) {
  const cairo_status_t st = cairo_surface_write_to_png(surface_, path.c_str());
  return st == CAIRO_STATUS_SUCCESS ? "" : path + ": " + cairo_status_to_string(st);
}

}  // namespace swarm::view
