#include "object_library.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rng.h"

namespace homesight::io::sim {

namespace {

constexpr float kPif = 3.14159265358979323846f;

// ---- palette (linear reflectance)
const Vec3 kRed(0.55f, 0.05f, 0.04f), kBlue(0.05f, 0.12f, 0.45f), kBlack(0.03f, 0.03f, 0.03f),
    kWhite(0.78f, 0.78f, 0.76f), kGrey(0.30f, 0.30f, 0.30f), kDarkGrey(0.10f, 0.10f, 0.10f),
    kLightGrey(0.55f, 0.55f, 0.55f), kWood(0.42f, 0.25f, 0.12f), kLightWood(0.60f, 0.45f, 0.28f),
    kDarkWood(0.20f, 0.11f, 0.05f), kCardboard(0.50f, 0.36f, 0.20f), kGreen(0.10f, 0.35f, 0.08f),
    kYellow(0.72f, 0.56f, 0.05f), kBeige(0.65f, 0.58f, 0.45f), kTerracotta(0.50f, 0.22f, 0.12f),
    kLeather(0.30f, 0.15f, 0.07f);

Material matte(const Vec3& c) {
  Material m;
  m.albedo = c;
  return m;
}
Material fabric(const Vec3& c) {
  Material m;
  m.albedo = c;
  m.albedo2 = c * 0.7f;
  m.texture = Texture::Noise;
  m.scale = 0.03f;
  return m;
}
Material plastic(const Vec3& c, float spec = 0.3f) {
  Material m;
  m.albedo = c;
  m.specular = spec;
  m.shininess = 40.0f;
  return m;
}
Material metal(const Vec3& c) {
  Material m;
  m.albedo = c;
  m.specular = 0.7f;
  m.shininess = 60.0f;
  return m;
}
Material wood(const Vec3& c) {
  Material m;
  m.albedo = c;
  m.albedo2 = c * 0.75f;
  m.texture = Texture::Noise;
  m.scale = 0.04f;
  return m;
}
Material stripes(const Vec3& a, const Vec3& b, float period, int axis) {
  Material m;
  m.albedo = a;
  m.albedo2 = b;
  m.texture = Texture::Stripes;
  m.scale = period;
  m.axis = axis;
  return m;
}
// A printed panel (label, logo) on the +x face of a box of half extents h centred at the origin.
Material printed(const Vec3& base, const Vec3& ink, const Vec3& h, float width, float height, float line = 0.02f) {
  Material m;
  m.albedo = base;
  m.albedo2 = ink;
  m.texture = Texture::Panel;
  m.scale = line;
  m.panel_lo = Vec3(h[0] - 0.01f, -0.5f * width, -0.5f * height);
  m.panel_hi = Vec3(h[0] + 0.01f, 0.5f * width, 0.5f * height);
  return m;
}

// Rotation taking local z to `dir`.
Mat3 z_to(const Vec3& dir) {
  return Eigen::Quaternionf::FromTwoVectors(Vec3::UnitZ(), dir.normalized()).toRotationMatrix();
}

class Builder {
 public:
  Builder(int id, std::string name, std::string category, std::string colours, std::string texture) {
    o_.id = id;
    o_.name = std::move(name);
    o_.category = std::move(category);
    o_.colours = std::move(colours);
    o_.texture = std::move(texture);
  }
  int mat(const Material& m) {
    o_.materials.push_back(m);
    return static_cast<int>(o_.materials.size()) - 1;
  }
  // Full sizes (not half) for boxes; centre in the object frame.
  Builder& box(const Vec3& c, const Vec3& full, int m, const Mat3& R = Mat3::Identity()) {
    return add(Shape::Box, c, R, full * 0.5f, m);
  }
  // A cone frustum (r0 bottom, r1 top) of height h, axis local z rotated by R.
  Builder& cyl(const Vec3& c, float r0, float r1, float h, int m, const Mat3& R = Mat3::Identity()) {
    return add(Shape::Cylinder, c, R, Vec3(r0, r1, 0.5f * h), m);
  }
  Builder& rod(const Vec3& a, const Vec3& b, float r, int m) {
    return cyl(0.5f * (a + b), r, r, (b - a).norm(), m, z_to(b - a));
  }
  Builder& ell(const Vec3& c, const Vec3& radii, int m, const Mat3& R = Mat3::Identity()) {
    return add(Shape::Ellipsoid, c, R, radii, m);
  }
  // Four square legs of side t from z0 to z0 + h at (±hx, ±hy).
  Builder& legs(float hx, float hy, float h, float t, int m, float z0 = 0.0f) {
    for (float sx : {-1.0f, 1.0f})
      for (float sy : {-1.0f, 1.0f}) box(Vec3(sx * hx, sy * hy, z0 + 0.5f * h), Vec3(t, t, h), m);
    return *this;
  }
  Builder& round_legs(float hx, float hy, float h, float r, int m, float z0 = 0.0f) {
    for (float sx : {-1.0f, 1.0f})
      for (float sy : {-1.0f, 1.0f}) cyl(Vec3(sx * hx, sy * hy, z0 + 0.5f * h), r, r, h, m);
    return *this;
  }
  ObjectModel done() {
    Box3 b;
    for (const Part& p : o_.parts) {
      Primitive prim;
      prim.shape = p.shape;
      prim.R = p.R;
      prim.t = p.centre;
      prim.size = p.size;
      b.extend(world_bounds(prim));
    }
    o_.extent = b.sizes();
    o_.centre = b.center();
    return o_;
  }

 private:
  Builder& add(Shape s, const Vec3& c, const Mat3& R, const Vec3& size, int m) {
    Part p;
    p.shape = s;
    p.centre = c;
    p.R = R;
    p.size = size;
    p.material = m;
    o_.parts.push_back(p);
    return *this;
  }
  ObjectModel o_;
};

// ---- families of the same shape

ObjectModel sofa(int id, const std::string& colour_name, const Vec3& c) {
  Builder b(id, colour_name + " sofa", "sofa", colour_name + ", dark wood legs", "fabric noise");
  const int f = b.mat(fabric(c)), cushion = b.mat(fabric(c * 0.85f)), leg = b.mat(matte(kDarkWood));
  b.box({0, 0, 0.25f}, {0.85f, 1.8f, 0.3f}, f);
  for (float y : {-0.42f, 0.42f}) b.box({0.05f, y, 0.46f}, {0.7f, 0.82f, 0.12f}, cushion);
  b.box({-0.32f, 0, 0.62f}, {0.2f, 1.8f, 0.74f}, f);
  for (float y : {-0.42f, 0.42f}) b.box({-0.17f, y, 0.68f}, {0.12f, 0.8f, 0.4f}, cushion);
  for (float y : {-0.81f, 0.81f}) b.box({0, y, 0.42f}, {0.85f, 0.18f, 0.44f}, f);
  b.legs(0.36f, 0.84f, 0.1f, 0.05f, leg);
  return b.done();
}

ObjectModel office_chair(int id, const std::string& colour_name, const Vec3& c) {
  Builder b(id, colour_name + " office chair", "office chair",
            colour_name == "black" ? "black" : colour_name + ", black", "fabric noise");
  const int f = b.mat(fabric(c)), base = b.mat(plastic(kBlack, 0.3f)), steel = b.mat(metal(kLightGrey));
  for (int k = 0; k < 5; ++k) {
    const float a = 2.0f * kPif * k / 5.0f;
    const Vec3 dir(std::cos(a), std::sin(a), 0);
    b.box(Vec3(0, 0, 0.07f) + dir * 0.15f, {0.3f, 0.04f, 0.03f}, base, rot_z(a));
    b.ell(Vec3(0, 0, 0.03f) + dir * 0.29f, {0.03f, 0.03f, 0.03f}, base);
  }
  b.cyl({0, 0, 0.255f}, 0.025f, 0.025f, 0.35f, steel);
  b.box({0, 0, 0.41f}, {0.2f, 0.2f, 0.05f}, base);
  b.box({0.02f, 0, 0.47f}, {0.48f, 0.48f, 0.08f}, f);
  b.box({-0.25f, 0, 0.55f}, {0.04f, 0.06f, 0.3f}, base);
  b.box({-0.25f, 0, 0.82f}, {0.06f, 0.44f, 0.5f}, f, rot_y(-0.17f));
  for (float y : {-0.26f, 0.26f}) {
    b.box({0.0f, y, 0.6f}, {0.03f, 0.03f, 0.2f}, base);
    b.box({0.02f, y, 0.71f}, {0.26f, 0.06f, 0.03f}, base);
  }
  return b.done();
}

// A cabinet with `doors` doors side by side (or `drawers` stacked) and small metal handles.
ObjectModel cabinet(int id, const std::string& name, const std::string& colours, const std::string& texture,
                    float depth, float width, float height, const Material& body_mat, const Material& door_mat,
                    int doors) {
  Builder b(id, name, "cabinet", colours, texture);
  const int body = b.mat(body_mat), door = b.mat(door_mat), handle = b.mat(metal(kLightGrey)),
            plinth = b.mat(matte(body_mat.albedo * 0.5f));
  b.box({0, 0, 0.015f}, {depth - 0.02f, width - 0.02f, 0.03f}, plinth);
  b.box({0, 0, 0.03f + 0.5f * (height - 0.03f)}, {depth, width, height - 0.03f}, body);
  const float dw = (width - 0.04f) / doors - 0.01f;
  for (int k = 0; k < doors; ++k) {
    const float y = -0.5f * width + 0.02f + (k + 0.5f) * (width - 0.04f) / doors;
    b.box({0.5f * depth + 0.01f, y, 0.5f * height + 0.02f}, {0.02f, dw, height - 0.1f}, door);
    const float hy = y + (k % 2 == 0 ? 0.5f : -0.5f) * dw * 0.8f;
    b.box({0.5f * depth + 0.03f, hy, 0.55f * height}, {0.02f, 0.02f, 0.12f}, handle);
  }
  return b.done();
}

ObjectModel cardboard_box(int id, const std::string& name, float d, float w, float h) {
  Builder b(id, name, "cardboard box", "brown, black print", "printed panel, tape");
  const Vec3 half(0.5f * d, 0.5f * w, 0.5f * h);
  const int card = b.mat(printed(kCardboard, kDarkGrey, half, 0.5f * w, 0.45f * h, 0.02f));
  const int tape = b.mat(plastic(kCardboard * 1.25f, 0.4f));
  b.box({0, 0, 0.5f * h}, {d, w, h}, card);
  b.box({0, 0, h + 0.001f}, {d + 0.004f, 0.05f, 0.004f}, tape);
  return b.done();
}

ObjectModel office_extinguisher(int id) {
  Builder b(id, "red fire extinguisher", "fire extinguisher", "red, black, white label", "glossy, printed label");
  const Vec3 half(0.08f, 0.08f, 0.225f);
  Material body = printed(kRed, kWhite, half, 0.08f, 0.16f, 0.015f);
  body.specular = 0.4f;
  body.panel_lo = Vec3(0.03f, -0.05f, -0.1f);
  body.panel_hi = Vec3(0.09f, 0.05f, 0.08f);
  const int red = b.mat(body), black = b.mat(plastic(kBlack, 0.3f));
  b.cyl({0, 0, 0.015f}, 0.082f, 0.082f, 0.03f, black);
  b.cyl({0, 0, 0.255f}, 0.08f, 0.08f, 0.45f, red);
  b.ell({0, 0, 0.48f}, {0.08f, 0.08f, 0.04f}, red);
  b.box({0, 0, 0.535f}, {0.03f, 0.04f, 0.07f}, black);
  b.box({0.04f, 0, 0.575f}, {0.12f, 0.02f, 0.015f}, black);
  b.rod({0.0f, 0.02f, 0.55f}, {0.0f, 0.095f, 0.2f}, 0.01f, black);
  return b.done();
}

ObjectModel co2_extinguisher(int id) {
  Builder b(id, "CO2 fire extinguisher", "fire extinguisher", "red, black horn", "glossy");
  const int red = b.mat(plastic(kRed, 0.5f)), black = b.mat(plastic(kBlack, 0.3f));
  b.cyl({0, 0, 0.31f}, 0.1f, 0.1f, 0.62f, red);
  b.ell({0, 0, 0.64f}, {0.1f, 0.1f, 0.05f}, red);
  b.box({0, 0, 0.7f}, {0.04f, 0.05f, 0.08f}, black);
  b.rod({0.0f, 0.03f, 0.7f}, {0.0f, 0.11f, 0.5f}, 0.012f, black);
  b.cyl({0.0f, 0.14f, 0.38f}, 0.015f, 0.045f, 0.25f, black, rot_x(0.2f) * rot_x(kPif));
  return b.done();
}

ObjectModel backpack(int id, const std::string& colour_name, const Vec3& c) {
  Builder b(id, colour_name + " backpack", "bag", colour_name, "fabric noise");
  const int f = b.mat(fabric(c)), dark = b.mat(fabric(c * 0.6f + Vec3(0.01f, 0.01f, 0.01f)));
  b.ell({0, 0, 0.23f}, {0.12f, 0.17f, 0.23f}, f);
  b.box({0.1f, 0, 0.14f}, {0.06f, 0.24f, 0.16f}, f);
  for (float y : {-0.08f, 0.08f}) b.box({-0.12f, y, 0.26f}, {0.015f, 0.05f, 0.34f}, dark);
  b.box({0, 0, 0.48f}, {0.04f, 0.1f, 0.03f}, dark);
  return b.done();
}

ObjectModel chair(int id, const std::string& name, const std::string& colours, const std::string& texture,
                  const Material& mat) {
  Builder b(id, name, "chair", colours, texture);
  const int m = b.mat(mat);
  b.box({0, 0, 0.45f}, {0.42f, 0.42f, 0.04f}, m);
  b.legs(0.18f, 0.18f, 0.43f, 0.035f, m);
  for (float y : {-0.18f, 0.18f}) b.box({-0.19f, y, 0.69f}, {0.035f, 0.035f, 0.45f}, m);
  for (float z : {0.6f, 0.72f, 0.84f}) b.box({-0.19f, 0, z}, {0.02f, 0.34f, 0.05f}, m);
  return b.done();
}

ObjectModel bookshelf(int id, const std::string& name, const std::string& colours, const std::string& texture,
                      const Material& mat, int book_shelves) {
  Builder b(id, name, "bookshelf", colours, texture);
  const int m = b.mat(mat);
  const Vec3 book_colours[] = {kRed, kBlue, kGreen, kYellow, kWhite, kBlack, kBeige, kLeather};
  int book_mats[8];
  for (int i = 0; i < 8; ++i) book_mats[i] = b.mat(matte(book_colours[i]));
  for (float y : {-0.39f, 0.39f}) b.box({0, y, 0.8f}, {0.3f, 0.02f, 1.6f}, m);
  b.box({-0.145f, 0, 0.8f}, {0.01f, 0.76f, 1.6f}, m);
  const float shelves[] = {0.01f, 0.4f, 0.8f, 1.2f, 1.59f};
  for (float z : shelves) b.box({0, 0, z}, {0.3f, 0.76f, 0.02f}, m);
  Rng rng(1000 + static_cast<std::uint64_t>(id));
  for (int s = 0; s < book_shelves; ++s) {
    float y = -0.37f;
    const float z0 = shelves[s] + 0.01f;
    while (true) {
      const float w = static_cast<float>(rng.uniform(0.03, 0.06));
      const float h = static_cast<float>(rng.uniform(0.2, 0.3));
      if (y + w > 0.37f) break;
      b.box({-0.02f, y + 0.5f * w, z0 + 0.5f * h}, {0.22f, w - 0.002f, h}, book_mats[rng.integer(0, 7)]);
      y += w;
      if (rng.chance(0.15)) y += 0.08f;  // a gap
    }
  }
  return b.done();
}

ObjectModel suitcase(int id, const std::string& colour_name, const Vec3& c) {
  Builder b(id, colour_name + " suitcase", "suitcase", colour_name == "black" ? "black" : colour_name + ", black",
            "ribbed hard shell");
  Material shell = stripes(c, c * 0.75f, 0.05f, 1);
  shell.specular = 0.3f;
  const int m = b.mat(shell), black = b.mat(plastic(kBlack, 0.2f)), steel = b.mat(metal(kGrey));
  b.box({0, 0, 0.36f}, {0.25f, 0.45f, 0.62f}, m);
  for (float y : {-0.18f, 0.18f}) {
    b.cyl({-0.09f, y, 0.03f}, 0.03f, 0.03f, 0.03f, black, rot_x(kPif / 2));
    b.box({-0.09f, y * 0.6f, 0.75f}, {0.015f, 0.015f, 0.16f}, steel);
  }
  b.box({-0.09f, 0, 0.83f}, {0.03f, 0.24f, 0.025f}, black);
  return b.done();
}

ObjectModel exercise_ball(int id, const std::string& colour_name, const Vec3& c, float r) {
  Builder b(id, colour_name + " exercise ball", "ball", colour_name, "glossy");
  const int m = b.mat(plastic(c, 0.5f));
  b.ell({0, 0, r}, {r, r, r}, m);
  return b.done();
}

// ---- the library

std::vector<ObjectModel> build_library() {
  std::vector<ObjectModel> lib;
  auto add = [&](ObjectModel o) {
    if (o.id != static_cast<int>(lib.size())) throw std::logic_error("object library ids out of order: " + o.name);
    lib.push_back(std::move(o));
  };
  add(sofa(0, "red", kRed));
  add(sofa(1, "blue", kBlue));
  add(sofa(2, "black", kBlack));
  add(office_chair(3, "red", kRed));
  add(office_chair(4, "blue", kBlue));
  add(office_chair(5, "black", kBlack));
  {
    Builder b(6, "white armchair", "armchair", "white", "fabric noise");
    const int f = b.mat(fabric(kWhite)), c = b.mat(fabric(kWhite * 0.9f)), leg = b.mat(matte(kDarkWood));
    b.box({0, 0, 0.25f}, {0.8f, 0.85f, 0.3f}, f);
    b.box({0.05f, 0, 0.46f}, {0.65f, 0.55f, 0.12f}, c);
    b.box({-0.3f, 0, 0.61f}, {0.2f, 0.85f, 0.72f}, f);
    for (float y : {-0.35f, 0.35f}) b.box({0, y, 0.41f}, {0.8f, 0.15f, 0.42f}, f);
    b.legs(0.34f, 0.37f, 0.1f, 0.05f, leg);
    add(b.done());
  }
  add(cabinet(7, "wooden cabinet", "wood brown", "wood grain, door panels", 0.45f, 0.9f, 0.8f, wood(kWood),
              wood(kWood * 1.1f), 2));
  add(cabinet(8, "tall wooden cabinet", "wood brown", "wood grain, door panels", 0.5f, 0.8f, 1.8f, wood(kWood),
              wood(kWood * 1.1f), 2));
  add(cabinet(9, "white cabinet", "white", "matte, door panels", 0.45f, 0.8f, 1.2f, matte(kWhite),
              matte(kWhite * 0.95f), 2));
  {
    Builder b(10, "grey filing cabinet", "cabinet", "grey", "drawer fronts");
    const int body = b.mat(metal(kGrey)), front = b.mat(plastic(kGrey * 1.1f, 0.2f)), handle = b.mat(metal(kLightGrey));
    b.box({0, 0, 0.65f}, {0.6f, 0.45f, 1.3f}, body);
    for (int k = 0; k < 4; ++k) {
      const float z = 0.17f + 0.315f * k;
      b.box({0.31f, 0, z}, {0.02f, 0.41f, 0.29f}, front);
      b.box({0.33f, 0, z + 0.08f}, {0.03f, 0.12f, 0.02f}, handle);
    }
    add(b.done());
  }
  add(cardboard_box(11, "small cardboard box", 0.3f, 0.4f, 0.3f));
  add(cardboard_box(12, "large cardboard box", 0.5f, 0.6f, 0.5f));
  add(cardboard_box(13, "flat cardboard box", 0.6f, 0.8f, 0.25f));
  {
    Builder b(14, "white storage box", "box", "white", "glossy plastic");
    const int m = b.mat(plastic(kWhite, 0.3f)), lid = b.mat(plastic(kWhite * 0.9f, 0.3f));
    b.box({0, 0, 0.15f}, {0.4f, 0.6f, 0.3f}, m);
    b.box({0, 0, 0.325f}, {0.42f, 0.62f, 0.05f}, lid);
    add(b.done());
  }
  {
    Builder b(15, "black trashcan", "trashcan", "black", "matte plastic");
    const int m = b.mat(plastic(kBlack, 0.15f));
    b.cyl({0, 0, 0.225f}, 0.14f, 0.17f, 0.45f, m);
    b.cyl({0, 0, 0.46f}, 0.178f, 0.178f, 0.025f, m);
    add(b.done());
  }
  {
    Builder b(16, "grey metal trashcan", "trashcan", "grey", "brushed metal");
    const int m = b.mat(metal(kLightGrey)), dark = b.mat(plastic(kDarkGrey, 0.2f));
    b.cyl({0, 0, 0.01f}, 0.165f, 0.165f, 0.02f, dark);
    b.cyl({0, 0, 0.31f}, 0.16f, 0.16f, 0.58f, m);
    b.ell({0, 0, 0.6f}, {0.165f, 0.165f, 0.05f}, m);
    add(b.done());
  }
  {
    Builder b(17, "blue recycling bin", "trashcan", "blue, white symbol", "printed panel");
    const Vec3 half(0.225f, 0.225f, 0.36f);
    Material body = printed(kBlue, kWhite, half, 0.16f, 0.16f, 0.04f);
    body.specular = 0.2f;
    const int m = b.mat(body), lid = b.mat(plastic(kBlue * 0.8f, 0.2f));
    b.box({0, 0, 0.36f}, {0.45f, 0.45f, 0.72f}, m);
    b.box({0, 0, 0.74f}, {0.47f, 0.47f, 0.04f}, lid);
    add(b.done());
  }
  add(office_extinguisher(18));
  add(co2_extinguisher(19));
  {
    Builder b(20, "air conditioner", "air conditioner", "white, grey", "grille stripes");
    const int body = b.mat(plastic(kWhite, 0.2f)), grille = b.mat(stripes(kWhite * 0.9f, kGrey, 0.015f, 2)),
              panel = b.mat(plastic(kDarkGrey, 0.4f)), hose = b.mat(stripes(kLightGrey, kGrey, 0.02f, 2)),
              wheel = b.mat(plastic(kBlack, 0.1f));
    b.box({0, 0, 0.405f}, {0.35f, 0.45f, 0.75f}, body);
    b.box({0.176f, 0, 0.55f}, {0.01f, 0.35f, 0.28f}, grille);
    b.box({0.12f, 0, 0.782f}, {0.08f, 0.14f, 0.01f}, panel);
    b.cyl({-0.3f, 0, 0.55f}, 0.065f, 0.065f, 0.36f, hose, rot_y(-1.1f));
    for (float x : {-0.13f, 0.13f})
      for (float y : {-0.18f, 0.18f}) b.cyl({x, y, 0.02f}, 0.02f, 0.02f, 0.025f, wheel, rot_x(kPif / 2));
    add(b.done());
  }
  add(backpack(21, "black", kBlack));
  add(backpack(22, "blue", kBlue));
  {
    Builder b(23, "brown leather bag", "bag", "brown", "glossy leather");
    const int m = b.mat(plastic(kLeather, 0.25f)), dark = b.mat(plastic(kLeather * 0.6f, 0.2f));
    b.box({0, 0, 0.13f}, {0.16f, 0.4f, 0.26f}, m);
    for (float x : {-0.05f, 0.05f}) {
      for (float y : {-0.1f, 0.1f}) b.box({x, y, 0.31f}, {0.01f, 0.015f, 0.1f}, dark);
      b.box({x, 0, 0.36f}, {0.01f, 0.22f, 0.015f}, dark);
    }
    add(b.done());
  }
  {
    Builder b(24, "red shopping bag", "bag", "red, white logo", "printed panel");
    const Vec3 half(0.07f, 0.17f, 0.2f);
    const int m = b.mat(printed(kRed, kWhite, half, 0.16f, 0.14f, 0.03f)), h = b.mat(matte(kWhite * 0.8f));
    b.box({0, 0, 0.2f}, {0.14f, 0.34f, 0.4f}, m);
    for (float y : {-0.07f, 0.07f}) b.box({0, y, 0.44f}, {0.01f, 0.01f, 0.08f}, h);
    b.box({0, 0, 0.48f}, {0.01f, 0.15f, 0.01f}, h);
    add(b.done());
  }
  {
    Builder b(25, "wooden stool", "stool", "light wood", "wood grain");
    const int m = b.mat(wood(kLightWood));
    b.cyl({0, 0, 0.43f}, 0.17f, 0.17f, 0.04f, m);
    b.round_legs(0.085f, 0.085f, 0.41f, 0.018f, m);
    for (float y : {-0.085f, 0.085f}) b.box({0, y, 0.15f}, {0.17f, 0.015f, 0.02f}, m);
    add(b.done());
  }
  {
    Builder b(26, "black bar stool", "stool", "black, chrome", "padded seat, chrome");
    const int seat = b.mat(fabric(kBlack)), steel = b.mat(metal(kLightGrey));
    b.cyl({0, 0, 0.75f}, 0.18f, 0.18f, 0.06f, seat);
    b.cyl({0, 0, 0.38f}, 0.025f, 0.025f, 0.7f, steel);
    b.cyl({0, 0, 0.3f}, 0.2f, 0.2f, 0.015f, steel);
    b.cyl({0, 0, 0.015f}, 0.22f, 0.22f, 0.03f, steel);
    add(b.done());
  }
  {
    Builder b(27, "white plastic stool", "stool", "white", "glossy plastic");
    const int m = b.mat(plastic(kWhite, 0.3f));
    b.cyl({0, 0, 0.22f}, 0.19f, 0.16f, 0.44f, m);
    b.cyl({0, 0, 0.45f}, 0.17f, 0.17f, 0.02f, m);
    add(b.done());
  }
  {
    Builder b(28, "floor lamp", "lamp", "beige shade, black", "fabric shade");
    const int shade = b.mat(fabric(kBeige)), black = b.mat(plastic(kBlack, 0.3f));
    b.cyl({0, 0, 0.015f}, 0.14f, 0.14f, 0.03f, black);
    b.cyl({0, 0, 0.755f}, 0.012f, 0.012f, 1.45f, black);
    b.cyl({0, 0, 1.6f}, 0.22f, 0.13f, 0.3f, shade);
    add(b.done());
  }
  {
    Builder b(29, "black reading lamp", "lamp", "black", "glossy metal");
    const int m = b.mat(plastic(kBlack, 0.5f));
    b.cyl({0, 0, 0.0125f}, 0.09f, 0.09f, 0.025f, m);
    b.rod({0, 0, 0.02f}, {0.06f, 0, 0.28f}, 0.008f, m);
    b.rod({0.06f, 0, 0.28f}, {0.16f, 0, 0.4f}, 0.008f, m);
    b.cyl({0.18f, 0, 0.37f}, 0.08f, 0.03f, 0.12f, m, z_to(Vec3(-0.5f, 0, 1)));
    add(b.done());
  }
  {
    Builder b(30, "shopping caddie", "caddie", "chrome wire, red handle", "wire basket");
    const int steel = b.mat(metal(kLightGrey)), wheel = b.mat(plastic(kBlack, 0.1f)), red = b.mat(plastic(kRed, 0.4f));
    for (float x : {-0.3f, 0.3f})
      for (float y : {-0.22f, 0.22f}) b.cyl({x, y, 0.05f}, 0.05f, 0.05f, 0.03f, wheel, rot_x(kPif / 2));
    for (float y : {-0.22f, 0.22f}) b.box({0, y, 0.1f}, {0.7f, 0.02f, 0.02f}, steel);
    for (float y : {-0.24f, 0.24f}) b.box({-0.33f, y, 0.55f}, {0.02f, 0.02f, 0.9f}, steel);
    const float x0 = -0.35f, x1 = 0.35f, y0 = -0.26f, y1 = 0.26f, z0 = 0.5f, z1 = 0.95f;
    const float zs[] = {0.5f, 0.61f, 0.72f, 0.83f, 0.95f};
    for (float y : {y0, y1}) {
      for (float z : zs) b.box({0, y, z}, {x1 - x0, 0.012f, 0.012f}, steel);
      for (int k = 0; k < 8; ++k)
        b.box({x0 + 0.05f + 0.6f * k / 7.0f, y, 0.5f * (z0 + z1)}, {0.012f, 0.012f, z1 - z0}, steel);
    }
    for (float x : {x0, x1}) {
      for (float z : zs) b.box({x, 0, z}, {0.012f, y1 - y0, 0.012f}, steel);
      for (int k = 0; k < 6; ++k)
        b.box({x, y0 + 0.04f + 0.44f * k / 5.0f, 0.5f * (z0 + z1)}, {0.012f, 0.012f, z1 - z0}, steel);
    }
    b.box({0, 0, z0}, {x1 - x0, y1 - y0, 0.01f}, b.mat(stripes(kLightGrey, kDarkGrey, 0.03f, 0)));
    b.cyl({-0.4f, 0, 1.0f}, 0.015f, 0.015f, 0.55f, red, rot_x(kPif / 2));
    add(b.done());
  }
  add(chair(31, "wooden chair", "wood brown", "wood grain", wood(kWood)));
  {
    Builder b(32, "white plastic chair", "chair", "white", "glossy plastic");
    const int m = b.mat(plastic(kWhite, 0.3f));
    b.box({0, 0, 0.44f}, {0.45f, 0.45f, 0.04f}, m);
    b.round_legs(0.19f, 0.19f, 0.43f, 0.02f, m);
    b.box({-0.21f, 0, 0.66f}, {0.03f, 0.44f, 0.38f}, m, rot_y(-0.14f));
    add(b.done());
  }
  add(chair(33, "black chair", "black", "matte", matte(kBlack)));
  {
    Builder b(34, "wooden coffee table", "table", "wood brown", "wood grain");
    const int m = b.mat(wood(kWood));
    b.box({0, 0, 0.42f}, {0.6f, 1.0f, 0.04f}, m);
    b.legs(0.25f, 0.45f, 0.4f, 0.05f, m);
    add(b.done());
  }
  {
    Builder b(35, "white side table", "table", "white, chrome legs", "matte");
    const int m = b.mat(matte(kWhite)), steel = b.mat(metal(kLightGrey));
    b.box({0, 0, 0.55f}, {0.5f, 0.5f, 0.03f}, m);
    b.round_legs(0.22f, 0.22f, 0.535f, 0.015f, steel);
    b.box({0, 0, 0.2f}, {0.44f, 0.44f, 0.02f}, m);
    add(b.done());
  }
  add(bookshelf(36, "wooden bookshelf", "wood brown, coloured books", "wood grain, books", wood(kWood), 3));
  add(bookshelf(37, "white bookshelf", "white, coloured books", "matte, books", matte(kWhite), 2));
  {
    Builder b(38, "TV on a stand", "tv", "black", "glossy screen");
    const int stand = b.mat(wood(kDarkWood * 0.6f)), frame = b.mat(plastic(kBlack, 0.3f));
    Material screen = plastic(kDarkGrey * 0.5f, 0.8f);
    screen.shininess = 80.0f;
    const int scr = b.mat(screen);
    b.box({0, 0, 0.225f}, {0.4f, 1.0f, 0.45f}, stand);
    b.box({0, 0, 0.47f}, {0.15f, 0.3f, 0.04f}, frame);
    b.box({0, 0, 0.79f}, {0.06f, 1.0f, 0.6f}, frame);
    b.box({0.0325f, 0, 0.79f}, {0.005f, 0.94f, 0.54f}, scr);
    add(b.done());
  }
  {
    Builder b(39, "black computer tower", "computer", "black", "front vents");
    const int m = b.mat(plastic(kBlack, 0.3f)), vents = b.mat(stripes(kDarkGrey, kBlack, 0.01f, 2));
    b.box({0, 0, 0.225f}, {0.45f, 0.2f, 0.45f}, m);
    b.box({0.2275f, 0, 0.3f}, {0.005f, 0.16f, 0.2f}, vents);
    add(b.done());
  }
  {
    Builder b(40, "printer", "printer", "light grey, dark grey", "matte plastic");
    const int body = b.mat(plastic(kLightGrey, 0.2f)), lid = b.mat(plastic(kGrey, 0.2f)), paper = b.mat(matte(kWhite));
    b.box({0, 0, 0.11f}, {0.4f, 0.45f, 0.22f}, body);
    b.box({0, 0, 0.235f}, {0.36f, 0.43f, 0.03f}, lid);
    b.box({0.27f, 0, 0.06f}, {0.15f, 0.3f, 0.01f}, lid);
    b.box({0.25f, 0, 0.068f}, {0.12f, 0.21f, 0.005f}, paper);
    add(b.done());
  }
  {
    Builder b(41, "potted plant", "plant", "green, terracotta", "leaf noise");
    Material leaves = fabric(kGreen);
    leaves.albedo2 = kGreen * 0.4f;
    const int pot = b.mat(matte(kTerracotta)), soil = b.mat(matte(kDarkWood)), leaf = b.mat(leaves),
              stem = b.mat(matte(kDarkWood * 1.5f));
    b.cyl({0, 0, 0.15f}, 0.13f, 0.17f, 0.3f, pot);
    b.cyl({0, 0, 0.29f}, 0.16f, 0.16f, 0.01f, soil);
    b.cyl({0, 0, 0.38f}, 0.015f, 0.015f, 0.2f, stem);
    b.ell({0, 0, 0.58f}, {0.25f, 0.25f, 0.22f}, leaf);
    b.ell({0.08f, 0.06f, 0.76f}, {0.18f, 0.2f, 0.18f}, leaf);
    b.ell({-0.08f, -0.05f, 0.8f}, {0.15f, 0.15f, 0.15f}, leaf);
    add(b.done());
  }
  add(exercise_ball(42, "yellow", kYellow, 0.3f));
  add(exercise_ball(43, "green", kGreen, 0.27f));
  add(suitcase(44, "black", kBlack));
  add(suitcase(45, "blue", kBlue));
  {
    Builder b(46, "red vacuum cleaner", "vacuum cleaner", "red, grey, black", "glossy");
    const int red = b.mat(plastic(kRed, 0.5f)), grey = b.mat(metal(kGrey)), black = b.mat(plastic(kBlack, 0.2f));
    b.ell({0.1f, 0, 0.15f}, {0.2f, 0.14f, 0.13f}, red);
    for (float y : {-0.13f, 0.13f}) b.cyl({0.02f, y, 0.08f}, 0.08f, 0.08f, 0.03f, black, rot_x(kPif / 2));
    b.rod({-0.17f, 0, 0.05f}, {-0.17f, 0, 0.85f}, 0.016f, grey);
    b.box({-0.17f, 0, 0.025f}, {0.1f, 0.28f, 0.05f}, black);
    b.rod({0.2f, 0, 0.26f}, {-0.17f, 0, 0.8f}, 0.02f, black);
    add(b.done());
  }
  {
    Builder b(47, "white laundry basket", "basket", "white", "slotted plastic");
    Material slots = stripes(kWhite, kDarkGrey, 0.03f, 2);
    slots.specular = 0.2f;
    const int m = b.mat(slots), rim = b.mat(plastic(kWhite, 0.2f));
    b.cyl({0, 0, 0.225f}, 0.2f, 0.24f, 0.45f, m);
    b.cyl({0, 0, 0.46f}, 0.25f, 0.25f, 0.03f, rim);
    add(b.done());
  }
  {
    Builder b(48, "water cooler", "water cooler", "white, blue bottle", "glossy");
    Material water = plastic(kBlue * 1.3f, 0.6f);
    water.ir_albedo = 0.04f;  // water absorbs the Kinect's near-infrared
    const int body = b.mat(plastic(kWhite, 0.2f)), panel = b.mat(plastic(kLightGrey, 0.2f)), bottle = b.mat(water),
              hot = b.mat(plastic(kRed, 0.3f)), cold = b.mat(plastic(kBlue, 0.3f));
    b.box({0, 0, 0.5f}, {0.32f, 0.32f, 1.0f}, body);
    b.box({0.1625f, 0, 0.75f}, {0.005f, 0.2f, 0.3f}, panel);
    b.box({0.175f, -0.05f, 0.72f}, {0.03f, 0.03f, 0.04f}, hot);
    b.box({0.175f, 0.05f, 0.72f}, {0.03f, 0.03f, 0.04f}, cold);
    b.cyl({0, 0, 1.2f}, 0.13f, 0.13f, 0.4f, bottle);
    add(b.done());
  }
  {
    Builder b(49, "grey oil heater", "heater", "light grey", "fins");
    const int m = b.mat(plastic(kLightGrey, 0.3f)), dark = b.mat(plastic(kDarkGrey, 0.2f));
    for (int k = 0; k < 9; ++k) b.box({0, -0.2f + 0.05f * k, 0.36f}, {0.14f, 0.035f, 0.55f}, m);
    for (float z : {0.1f, 0.62f}) b.box({0, 0, z}, {0.06f, 0.44f, 0.04f}, m);
    b.box({0, 0.28f, 0.5f}, {0.12f, 0.08f, 0.15f}, dark);
    for (float y : {-0.15f, 0.15f}) b.box({0, y, 0.02f}, {0.25f, 0.04f, 0.04f}, dark);
    add(b.done());
  }
  {
    Builder b(50, "black floor fan", "fan", "black", "grille stripes");
    const int m = b.mat(plastic(kBlack, 0.3f)), guard = b.mat(stripes(kDarkGrey, kBlack, 0.015f, 1));
    b.cyl({0, 0, 0.02f}, 0.18f, 0.18f, 0.04f, m);
    b.cyl({0, 0, 0.415f}, 0.02f, 0.02f, 0.75f, m);
    b.ell({-0.05f, 0, 1.0f}, {0.1f, 0.08f, 0.08f}, m);
    b.cyl({0.06f, 0, 1.0f}, 0.23f, 0.23f, 0.1f, guard, rot_y(kPif / 2));
    add(b.done());
  }
  {
    Builder b(51, "yellow toy box", "box", "yellow, printed face", "printed panel");
    const Vec3 half(0.2f, 0.3f, 0.18f);
    Material body = printed(kYellow, kRed, half, 0.3f, 0.2f, 0.05f);
    body.specular = 0.25f;
    const int m = b.mat(body), lid = b.mat(plastic(kYellow * 0.85f, 0.25f));
    b.box({0, 0, 0.18f}, {0.4f, 0.6f, 0.36f}, m);
    b.box({0, 0, 0.38f}, {0.42f, 0.62f, 0.04f}, lid);
    add(b.done());
  }
  return lib;
}

}  // namespace

const std::vector<ObjectModel>& object_library() {
  static const std::vector<ObjectModel> lib = build_library();
  return lib;
}

const ObjectModel& library_object(int id) {
  const auto& lib = object_library();
  if (id < 0 || id >= static_cast<int>(lib.size()))
    throw std::out_of_range("no object with id " + std::to_string(id) + " (the library has 0.." +
                            std::to_string(lib.size() - 1) + ")");
  return lib[static_cast<std::size_t>(id)];
}

int find_object(const std::string& name) {
  for (const auto& o : object_library())
    if (o.name == name) return o.id;
  return -1;
}

const std::vector<int>& object_selection_order() {
  static const std::vector<int> order = [] {
    std::vector<int> o = {3, 0, 8,  11, 15, 18, 20, 21, 26, 28, 30, 5,  // small offline set (12)
                          1, 7, 12, 16, 25, 31, 44, 41, 23, 4,  9};     // ... online room (23)
    std::vector<bool> used(object_library().size(), false);
    for (int id : o) used[static_cast<std::size_t>(id)] = true;
    for (std::size_t id = 0; id < used.size(); ++id)
      if (!used[id]) o.push_back(static_cast<int>(id));
    return o;
  }();
  return order;
}

std::vector<int> select_objects(int count) {
  const auto& order = object_selection_order();
  const int n = std::clamp(count, 0, static_cast<int>(order.size()));
  return std::vector<int>(order.begin(), order.begin() + n);
}

}  // namespace homesight::io::sim
