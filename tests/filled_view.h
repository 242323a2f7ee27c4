#pragma once
// The arena's view (core/arena_view.h) with every field a value of its own,
// and a field-by-field comparison: the view's codecs' round trips
// (tests/dds/wire_view_test.cc, the view file's, the JSON). Why the values
// are what they are: tests/filled_messages.h. The field counts stop the
// build when a view struct grows.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/arena_view.h"
#include "tests/field_count.h"
#include "tests/filled_messages.h"

namespace swarm::test {

SWARM_EXPECT_FIELDS(ArenaShape, 9);
inline ArenaShape filled_shape() {
  ArenaShape s;
  s.width = 1024.5f;
  s.height = 536.25f;
  s.boxes = {{10.5f, 20.5f, 30.5f, 40.5f}, {50.25f, 60.25f, 70.25f, 80.25f}};
  s.walls = {{90.125f, 100.125f, 110.125f, 120.125f}};
  s.robot_diameter = 9.5f;
  s.plant_radius = 4.25f;
  s.proximity_range = 14.5f;
  s.plant_ray_range = 13.75f;
  s.smell_range = 128.5f;
  return s;
}

SWARM_EXPECT_FIELDS(BodyInView, 8);
// Robot `k`'s body: every number its own.
inline BodyInView filled_body(uint32_t k) {
  BodyInView b;
  b.x = 100.5f + k;
  b.y = 200.25f + k;
  b.heading = 0.125f + 0.0625f * k;
  b.left = -0.375f - 0.125f * k;
  b.right = 0.625f + 0.125f * k;
  b.collided = k % 2 == 1;
  b.collisions = 0x1'0000'0900 + k;
  b.plants_eaten = 0x1'0000'0a00 + k;
  return b;
}

SWARM_EXPECT_FIELDS(ArenaView, 6);
inline ArenaView filled_view(bool with_minds) {
  ArenaView v;
  v.tick = 0x8'0000'0081;
  v.season = 2;
  v.shape = filled_shape();
  for (uint32_t k = 0; k < 3; ++k) v.bodies.push_back(filled_body(k));
  v.plants = {{300.5f, 310.5f}, {320.25f, 330.25f}, {340.125f, 350.125f}, {360.0625f, 370.0625f}};
  if (with_minds) {
    for (uint32_t k = 0; k < 3; ++k) {
      MindInView m = filled_mind();
      m.tau += k;
      m.genome_id += k;
      m.lineage += 2 * k;
      v.minds.push_back(m);
    }
  }
  return v;
}

inline void expect_same(const ArenaShape& got, const ArenaShape& want) {
  EXPECT_EQ(got.width, want.width);
  EXPECT_EQ(got.height, want.height);
  EXPECT_EQ(got.boxes, want.boxes);
  EXPECT_EQ(got.walls, want.walls);
  EXPECT_EQ(got.robot_diameter, want.robot_diameter);
  EXPECT_EQ(got.plant_radius, want.plant_radius);
  EXPECT_EQ(got.proximity_range, want.proximity_range);
  EXPECT_EQ(got.plant_ray_range, want.plant_ray_range);
  EXPECT_EQ(got.smell_range, want.smell_range);
}
inline void expect_same(const BodyInView& got, const BodyInView& want) {
  EXPECT_EQ(got.x, want.x);
  EXPECT_EQ(got.y, want.y);
  EXPECT_EQ(got.heading, want.heading);
  EXPECT_EQ(got.left, want.left);
  EXPECT_EQ(got.right, want.right);
  EXPECT_EQ(got.collided, want.collided);
  EXPECT_EQ(got.collisions, want.collisions);
  EXPECT_EQ(got.plants_eaten, want.plants_eaten);
}
inline void expect_same(const ArenaView& got, const ArenaView& want) {
  EXPECT_EQ(got.tick, want.tick);
  EXPECT_EQ(got.season, want.season);
  expect_same(got.shape, want.shape);
  ASSERT_EQ(got.bodies.size(), want.bodies.size());
  for (size_t i = 0; i < want.bodies.size(); ++i) {
    SCOPED_TRACE("body " + std::to_string(i));
    expect_same(got.bodies[i], want.bodies[i]);
  }
  EXPECT_EQ(got.plants, want.plants);
  ASSERT_EQ(got.minds.size(), want.minds.size());
  for (size_t i = 0; i < want.minds.size(); ++i) {
    SCOPED_TRACE("mind " + std::to_string(i));
    expect_same(got.minds[i], want.minds[i]);
  }
}

}  // namespace swarm::test
