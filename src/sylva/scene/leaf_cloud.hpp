#pragma once
// RAMI-style leaf clouds: a file of disc leaves, one per line `R Xc Yc Zc Dx Dy Dz` (radius, centre
// relative to the crown, normal; metres), instanced at the crown positions of a second file of lines
// `x y z` (metres, scene frame). Blank lines and `#` comments are skipped. Every instance's leaves are
// patches of their own; ray casting holds one copy of the cloud (Scene::add_disc_cloud).

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include <sylva/scene/scene.hpp>

namespace sylva {

// InputError naming the file, line and value for a malformed line, a non-finite value, a radius <= 0 or a
// zero normal; IoError when the file cannot be read. Normals are normalised.
std::vector<Disc> read_leaf_cloud(const std::filesystem::path& file);
std::vector<Disc> read_leaf_cloud(std::istream& in, const std::string& name);

std::vector<Vec3> read_positions(const std::filesystem::path& file);
std::vector<Vec3> read_positions(std::istream& in, const std::string& name);

}  // namespace sylva
