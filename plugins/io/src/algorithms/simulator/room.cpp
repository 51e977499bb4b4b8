#include "room.h"

#include <algorithm>
#include <cmath>

#include "homesight/types/frame.h"

namespace homesight::io::sim {

namespace {

constexpr std::uint8_t kFloor = static_cast<std::uint8_t>(PixelClass::Floor);
constexpr std::uint8_t kWall = static_cast<std::uint8_t>(PixelClass::Wall);
constexpr std::uint8_t kOther = static_cast<std::uint8_t>(PixelClass::Other);
constexpr float kWallThickness = 0.1f;

Material floor_material(const RoomSpec& r) {
  Material m;
  m.albedo = r.floor_colour;
  switch (r.floor) {
    case FloorKind::Wood:
      m.texture = Texture::Wood;
      m.scale = 0.15f;  // plank width
      m.albedo2 = r.floor_colour * 0.35f;
      m.specular = 0.15f;
      break;
    case FloorKind::Tiles:
      m.texture = Texture::Tiles;
      m.scale = 0.4f;
      m.albedo2 = Vec3(0.25f, 0.25f, 0.24f);
      m.specular = 0.25f;
      break;
    case FloorKind::Carpet:
      m.texture = Texture::Carpet;
      m.scale = 0.012f;
      break;
  }
  return m;
}

// Local frame of something standing against wall `w`, facing into the room (x = inward).
Mat3 facing_room(const WallFrame& f) {
  Mat3 R;
  R.col(0) = f.inward;
  R.col(1) = f.along * -1.0f;
  R.col(2) = Vec3::UnitZ();
  return R;
}

void add_wall(const RoomSpec& room, int w, int material, int sky_material, Scene& scene) {
  const WallFrame f = room.wall(w);
  Mat3 R;
  R.col(0) = f.along;
  R.col(1) = f.inward;
  R.col(2) = Vec3::UnitZ();
  const float H = room.wall_height;
  auto piece = [&](float u0, float u1, float z0, float z1) {
    if (u1 - u0 < 1e-3f || z1 - z0 < 1e-3f) return;
    const Vec3 c = f.origin + f.along * (0.5f * (u0 + u1)) - f.inward * (0.5f * kWallThickness) +
                   Vec3::UnitZ() * (0.5f * (z0 + z1));
    scene.add_primitive(Shape::Box, c, R, Vec3(0.5f * (u1 - u0), 0.5f * kWallThickness, 0.5f * (z1 - z0)), material, 0,
                        kWall);
  };
  std::vector<RoomSpec::Opening> openings;
  for (const auto& o : room.windows)
    if (o.wall == w) openings.push_back(o);
  std::sort(openings.begin(), openings.end(), [](const auto& a, const auto& b) { return a.along < b.along; });
  float prev = -kWallThickness;
  for (const auto& o : openings) {
    const float a0 = std::max(prev, o.along - 0.5f * o.width), a1 = o.along + 0.5f * o.width;
    const float z0 = o.sill, z1 = std::min(H, o.sill + o.height);
    piece(prev, a0, 0.0f, H);
    piece(a0, a1, 0.0f, z0);
    piece(a0, a1, z1, H);
    prev = a1;
    // The bright outside, just beyond the opening: never gives depth.
    const Vec3 c = f.origin + f.along * o.along + Vec3::UnitZ() * (0.5f * (z0 + z1)) - f.inward * 0.8f;
    scene.add_primitive(Shape::Box, c, R, Vec3(0.5f * o.width + 0.6f, 0.02f, 0.5f * (z1 - z0) + 0.6f), sky_material, 0,
                        kOther);
    Window win;
    win.centre = f.origin + f.along * o.along + Vec3::UnitZ() * (0.5f * (z0 + z1));
    win.u = f.along;
    win.v = Vec3::UnitZ();
    win.normal = f.inward;
    win.hu = 0.5f * (a1 - a0);
    win.hv = 0.5f * (z1 - z0);
    scene.windows.push_back(win);
  }
  piece(prev, f.length + kWallThickness, 0.0f, H);
}

void add_fixture(const RoomSpec& room, const RoomSpec::Fixture& fx, Scene& scene) {
  const WallFrame f = room.wall(fx.wall);
  const Mat3 R = facing_room(f);
  const Vec3 base = f.origin + f.along * fx.along;
  Material body;
  body.albedo = fx.colour;
  body.albedo2 = fx.colour * 0.85f;
  body.texture = Texture::Noise;
  body.scale = 0.05f;
  Material handle;
  handle.albedo = Vec3(0.55f, 0.55f, 0.55f);
  handle.specular = 0.7f;
  handle.shininess = 60.0f;
  const int mb = scene.add_material(body), mh = scene.add_material(handle);
  Material door_face = body;
  door_face.albedo = fx.colour * 1.08f;
  const int md = scene.add_material(door_face);
  if (fx.kind == RoomSpec::Fixture::Cupboard) {
    scene.add_primitive(Shape::Box, base + f.inward * (0.5f * fx.depth + 0.01f) + Vec3::UnitZ() * (0.5f * fx.height), R,
                        Vec3(0.5f * fx.depth, 0.5f * fx.width, 0.5f * fx.height), mb, 0, kOther);
    for (float s : {-0.25f, 0.25f}) {
      const Vec3 c =
          base + f.inward * (fx.depth + 0.02f) - f.along * (s * fx.width) + Vec3::UnitZ() * (0.5f * fx.height + 0.02f);
      scene.add_primitive(Shape::Box, c, R, Vec3(0.01f, 0.25f * fx.width - 0.01f, 0.5f * fx.height - 0.06f), md, 0,
                          kOther);
      scene.add_primitive(Shape::Box, c + f.inward * 0.02f + f.along * (s > 0 ? 0.2f : -0.2f) * fx.width * 0.25f, R,
                          Vec3(0.01f, 0.01f, 0.08f), mh, 0, kOther);
    }
  } else {
    Material frame;
    frame.albedo = room.wall_colour * 0.85f;
    const int mf = scene.add_material(frame);
    scene.add_primitive(Shape::Box, base + f.inward * 0.01f + Vec3::UnitZ() * (0.5f * fx.height + 0.03f), R,
                        Vec3(0.01f, 0.5f * fx.width + 0.06f, 0.5f * fx.height + 0.03f), mf, 0, kOther);
    scene.add_primitive(Shape::Box, base + f.inward * 0.03f + Vec3::UnitZ() * (0.5f * fx.height), R,
                        Vec3(0.5f * fx.depth, 0.5f * fx.width, 0.5f * fx.height), mb, 0, kOther);
    scene.add_primitive(Shape::Box, base + f.inward * 0.07f + f.along * (0.4f * fx.width) + Vec3::UnitZ() * 1.0f, R,
                        Vec3(0.03f, 0.06f, 0.01f), mh, 0, kOther);
  }
}

}  // namespace

const char* to_string(FloorKind k) {
  switch (k) {
    case FloorKind::Wood:
      return "wood";
    case FloorKind::Tiles:
      return "tiles";
    case FloorKind::Carpet:
      return "carpet";
  }
  return "?";
}

WallFrame RoomSpec::wall(int w) const {
  WallFrame f;
  switch (w & 3) {
    case 0:
      f = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), size_x};
      break;
    case 1:
      f = {Vec3(size_x, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), size_y};
      break;
    case 2:
      f = {Vec3(size_x, size_y, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), size_x};
      break;
    default:
      f = {Vec3(0, size_y, 0), Vec3(0, -1, 0), Vec3(1, 0, 0), size_y};
      break;
  }
  return f;
}

bool overlaps(const Footprint& a, const Footprint& b, float margin) {
  // Separating axis test of two rectangles, each grown by margin / 2.
  const Footprint* r[2] = {&a, &b};
  const float ca[2] = {std::cos(a.yaw), std::cos(b.yaw)}, sa[2] = {std::sin(a.yaw), std::sin(b.yaw)};
  const float dx = b.x - a.x, dy = b.y - a.y;
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 2; ++k) {
      const float ax = k == 0 ? ca[i] : -sa[i], ay = k == 0 ? sa[i] : ca[i];
      float extent = 0.0f;
      for (int j = 0; j < 2; ++j) {
        const float hx = r[j]->hx + 0.5f * margin, hy = r[j]->hy + 0.5f * margin;
        extent += hx * std::abs(ax * ca[j] + ay * sa[j]) + hy * std::abs(-ax * sa[j] + ay * ca[j]);
      }
      if (std::abs(dx * ax + dy * ay) > extent) return false;
    }
  }
  return true;
}

float distance_to(const Footprint& f, float px, float py) {
  const float c = std::cos(f.yaw), s = std::sin(f.yaw);
  const float lx = (px - f.x) * c + (py - f.y) * s, ly = -(px - f.x) * s + (py - f.y) * c;
  const float ex = std::max(0.0f, std::abs(lx) - f.hx), ey = std::max(0.0f, std::abs(ly) - f.hy);
  return std::hypot(ex, ey);
}

std::vector<Footprint> fixture_footprints(const RoomSpec& room) {
  std::vector<Footprint> out;
  for (const auto& fx : room.fixtures) {
    const WallFrame f = room.wall(fx.wall);
    const float depth = fx.kind == RoomSpec::Fixture::Door ? 0.9f : fx.depth;  // a door swings
    const Vec3 c = f.origin + f.along * fx.along + f.inward * (0.5f * depth);
    out.push_back({c[0], c[1], std::atan2(f.inward[1], f.inward[0]), 0.5f * depth, 0.5f * fx.width + 0.05f});
  }
  return out;
}

void build_room(const RoomSpec& room, Scene& scene) {
  bool open = false;
  for (bool w : room.walls) open |= !w;
  const float margin = open ? 8.0f : room.floor_margin;
  const int floor_mat = scene.add_material(floor_material(room));
  scene.add_primitive(Shape::Box, Vec3(0.5f * room.size_x, 0.5f * room.size_y, -0.025f), Mat3::Identity(),
                      Vec3(0.5f * room.size_x + margin, 0.5f * room.size_y + margin, 0.025f), floor_mat, 0, kFloor);
  Material paint;
  paint.albedo = room.wall_colour;
  paint.albedo2 = room.wall_colour * 0.94f;
  paint.texture = Texture::Noise;
  paint.scale = 0.4f;
  const int wall_mat = scene.add_material(paint);
  Material sky;
  sky.albedo = Vec3::Zero();
  sky.emission = room.sky;
  sky.no_depth = true;
  const int sky_mat = scene.add_material(sky);
  for (int w = 0; w < 4; ++w)
    if (room.walls[w]) add_wall(room, w, wall_mat, sky_mat, scene);
  for (const auto& fx : room.fixtures) add_fixture(room, fx, scene);
  for (const auto& cord : room.cords) {
    Material m;
    m.albedo = cord.colour;
    m.specular = 0.2f;
    const int mc = scene.add_material(m);
    const Vec3 a = cord.a + Vec3(0, 0, 0.006f), b = cord.b + Vec3(0, 0, 0.006f);
    const Mat3 R = Eigen::Quaternionf::FromTwoVectors(Vec3::UnitZ(), (b - a).normalized()).toRotationMatrix();
    scene.add_primitive(Shape::Cylinder, 0.5f * (a + b), R, Vec3(0.006f, 0.006f, 0.5f * (b - a).norm()), mc, 0, kOther);
  }
}

RoomSpec random_room(Rng& rng, float size_x, float size_y, int wall_count, int max_windows, bool clutter) {
  RoomSpec r;
  r.size_x = size_x;
  r.size_y = size_y;
  const int fk = rng.integer(0, 2);
  r.floor = static_cast<FloorKind>(fk);
  const Vec3 woods[] = {{0.42f, 0.26f, 0.13f}, {0.58f, 0.42f, 0.25f}, {0.25f, 0.14f, 0.07f}};
  const Vec3 tiles[] = {{0.7f, 0.7f, 0.68f}, {0.55f, 0.5f, 0.42f}, {0.35f, 0.35f, 0.36f}};
  const Vec3 carpets[] = {{0.3f, 0.3f, 0.32f}, {0.15f, 0.2f, 0.35f}, {0.5f, 0.42f, 0.32f}};
  const int shade = rng.integer(0, 2);
  r.floor_colour = r.floor == FloorKind::Wood    ? woods[shade]
                   : r.floor == FloorKind::Tiles ? tiles[shade]
                                                 : carpets[shade];
  const Vec3 paints[] = {{0.72f, 0.7f, 0.64f}, {0.8f, 0.8f, 0.78f}, {0.62f, 0.66f, 0.6f}, {0.7f, 0.6f, 0.5f}};
  r.wall_colour = paints[rng.integer(0, 3)];
  wall_count = std::clamp(wall_count, 2, 4);
  if (wall_count < 4) {
    // Drop walls so the remaining ones stay connected (an L-shaped corner for two).
    const int start = rng.integer(0, 3);
    for (int k = 0; k < 4 - wall_count; ++k) r.walls[(start + k) & 3] = false;
  }
  // Windows on present walls, away from the corners.
  const int n_windows = max_windows > 0 ? rng.integer(std::min(1, max_windows), max_windows) : 0;
  for (int k = 0, tries = 0; k < n_windows && tries < 50; ++tries) {
    const int w = rng.integer(0, 3);
    if (!r.walls[w]) continue;
    const float len = r.wall(w).length;
    const float width = static_cast<float>(rng.uniform(0.8, 1.6));
    if (len < width + 1.2f) continue;
    const float along = static_cast<float>(rng.uniform(0.6 + 0.5 * width, len - 0.6 - 0.5 * width));
    bool clash = false;
    for (const auto& o : r.windows)
      if (o.wall == w && std::abs(o.along - along) < 0.5f * (o.width + width) + 0.4f) clash = true;
    if (clash) continue;
    r.windows.push_back(
        {w, along, width, static_cast<float>(rng.uniform(0.8, 1.0)), static_cast<float>(rng.uniform(1.0, 1.4))});
    ++k;
  }
  if (clutter) {
    auto free_spot = [&](int w, float along, float width) {
      for (const auto& o : r.windows)
        if (o.wall == w && std::abs(o.along - along) < 0.5f * (o.width + width) + 0.1f) return false;
      for (const auto& f : r.fixtures)
        if (f.wall == w && std::abs(f.along - along) < 0.5f * (f.width + width) + 0.1f) return false;
      return true;
    };
    auto place = [&](RoomSpec::Fixture fx) {
      for (int tries = 0; tries < 30; ++tries) {
        const int w = rng.integer(0, 3);
        if (!r.walls[w]) continue;
        const float len = r.wall(w).length;
        if (len < fx.width + 1.0f) continue;
        const float along = static_cast<float>(rng.uniform(0.3 + 0.5 * fx.width, len - 0.3 - 0.5 * fx.width));
        // A cupboard taller than a window sill cannot stand in front of a window.
        if (!free_spot(w, along, fx.width)) continue;
        fx.wall = w;
        fx.along = along;
        r.fixtures.push_back(fx);
        return;
      }
    };
    const Vec3 cupboard_colours[] = {{0.75f, 0.74f, 0.7f}, {0.45f, 0.3f, 0.16f}, {0.6f, 0.6f, 0.62f}};
    if (rng.chance(0.6))
      place({RoomSpec::Fixture::Cupboard, 0, 0, static_cast<float>(rng.uniform(1.2, 2.0)), 0.6f,
             static_cast<float>(rng.uniform(2.0, 2.3)), cupboard_colours[rng.integer(0, 2)]});
    if (rng.chance(0.6))
      place({RoomSpec::Fixture::Door, 0, 0, 0.9f, 0.04f, 2.05f,
             rng.chance(0.5) ? Vec3(0.78f, 0.77f, 0.74f) : Vec3(0.4f, 0.26f, 0.14f)});
    const int cords = rng.integer(0, 2);
    for (int k = 0; k < cords; ++k) {
      // A power cord from a wall socket out across the floor.
      const int w = rng.integer(0, 3);
      const WallFrame f = r.wall(w);
      const float along = static_cast<float>(rng.uniform(0.5, f.length - 0.5));
      const Vec3 a = f.origin + f.along * along + f.inward * 0.02f;
      const float ang = static_cast<float>(rng.uniform(-0.8, 0.8));
      const Vec3 dir = (f.inward * std::cos(ang) + f.along * std::sin(ang)).normalized();
      const Vec3 b = a + dir * static_cast<float>(rng.uniform(0.8, 2.0));
      r.cords.push_back({a, b, rng.chance(0.5) ? Vec3(0.05f, 0.05f, 0.05f) : Vec3(0.8f, 0.8f, 0.78f)});
    }
  }
  return r;
}

}  // namespace homesight::io::sim
