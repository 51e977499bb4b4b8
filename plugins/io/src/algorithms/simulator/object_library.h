#pragma once
// The library of 52 household objects the simulated robot meets: stable ids and names, each built
// from primitives in its own frame (origin at the centre of its footprint on the floor, x towards
// its front, z up). Mirrors the thesis' offline database (§3.3, figure 3-11): same shape in
// different colours, similar shape and colour, same colour and different shapes, and many
// colourless objects.
#include <cmath>
#include <string>
#include <vector>

#include "scene.h"

namespace homesight::io::sim {

struct ObjectModel {
  int id = -1;
  std::string name;      // e.g. "red office chair"
  std::string category;  // e.g. "office chair"
  std::string colours;   // e.g. "red, black"
  std::string texture;   // e.g. "fabric noise"
  std::vector<Part> parts;
  std::vector<Material> materials;
  Vec3 extent = Vec3::Zero();  // bounding box size: depth (x), width (y), height (z), metres
  Vec3 centre = Vec3::Zero();  // bounding box centre in the object frame
  // Radius of the footprint's bounding circle, metres (placement).
  float footprint_radius() const { return 0.5f * std::hypot(extent[0], extent[1]); }
};

// All 52 objects, index = id.
const std::vector<ObjectModel>& object_library();
const ObjectModel& library_object(int id);  // throws for an unknown id
// Find by exact name, or -1.
int find_object(const std::string& name);

// The order in which presets take objects: the first N of it are the N-object subset, diverse
// from the start (the small offline set is the first 12, the online room the first 23).
const std::vector<int>& object_selection_order();
std::vector<int> select_objects(int count);

}  // namespace homesight::io::sim
