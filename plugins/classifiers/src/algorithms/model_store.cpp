// The model store: node state and the model directory with its manifest.
#include "model_store.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "homesight/atomic_file.h"
#include "homesight/serialize.h"
#include "state_io.h"

namespace homesight::classifiers {

namespace fs = std::filesystem;

namespace {

const Magic kStateMagic{'H', 'S', 'K', 'N', 'N', 'S', 'T', 0};
const Magic kObjectMagic{'H', 'S', 'K', 'N', 'N', 'O', 'B', 0};
constexpr std::uint32_t kStoreVersion = 1;
constexpr const char* kFormat = "homesight-knn-models";
// More bins than any histogram layout has (so bins() fits an int): a manifest asking for more is corrupt.
constexpr std::uint64_t kMaxBins = std::uint64_t(1) << 24;

void write_matrix(std::ostream& os, const RowMatrix& m) {
  bin::write<std::uint64_t>(os, static_cast<std::uint64_t>(m.rows()));
  bin::write<std::uint64_t>(os, static_cast<std::uint64_t>(m.cols()));
  os.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(m.size() * sizeof(float)));
}

RowMatrix read_matrix(std::istream& is, Eigen::Index rows, Eigen::Index cols, const std::string& what) {
  const auto r = bin::read<std::uint64_t>(is), c = bin::read<std::uint64_t>(is);
  if (r != static_cast<std::uint64_t>(rows) || c != static_cast<std::uint64_t>(cols))
    throw data_error(what + ": holds " + std::to_string(r) + " × " + std::to_string(c) +
                     " histograms, the manifest says " + std::to_string(rows) + " × " + std::to_string(cols));
  // Read before allocating the matrix: a short file must not cost rows × cols floats.
  std::vector<float> v;
  try {
    v = bin::read_array<float>(is, r * c);
  } catch (const Error&) {
    throw data_error(what + ": truncated");
  }
  // A NaN or infinite bin poisons every distance it enters, and was kept each time the store grew.
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw data_error(what + ": histogram " + std::to_string(i / std::size_t(cols)) + " has a non-finite value (" +
                       (std::isnan(v[i]) ? "nan" : "inf") + ") in bin " + std::to_string(i % std::size_t(cols)));
  return Eigen::Map<const RowMatrix>(v.data(), rows, cols);
}

std::string object_bytes(const StoredObject& o) {
  std::ostringstream os;
  write_header(os, kObjectMagic, kStoreVersion);
  bin::write_string(os, o.label);
  write_matrix(os, o.histograms);
  return os.str();
}

void write_atomically(const fs::path& path, const std::string& bytes) { write_file_atomic(path.string(), bytes); }

std::string read_bytes(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {};
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The manifest's fields, checked; everything but the histograms.
ModelStore from_manifest(const Json& m, const std::string& what) {
  try {
    if (!m.is_object() || m.value("format", std::string()) != kFormat)
      throw data_error(what + ": not a homesight nearest-neighbour model store (format is not \"" + kFormat + "\")");
    const int v = m.at("version").get<int>();
    if (v != static_cast<int>(kStoreVersion))
      throw data_error(what + ": model store version " + std::to_string(v) + ", this build reads version " +
                       std::to_string(kStoreVersion));
    ModelStore s;
    s.feature = m.at("feature").get<std::string>();
    s.feature_source = m.value("feature_source", Json());
    s.layout = m.at("layout").get<std::vector<int>>();
    s.metric = m.at("metric").get<std::string>();
    s.physical_threshold = m.at("physical_threshold").get<double>();
    s.viewing_angles = m.at("viewing_angles").get<int>();
    for (const auto& o : m.at("objects")) {
      StoredObject so;
      so.label = o.at("label").get<std::string>();
      so.examples = o.at("examples").get<std::size_t>();
      for (const auto& md : o.at("models")) {
        StoredModel sm;
        sm.sample = md.at("sample").get<std::string>();
        sm.threshold = md.at("threshold").get<float>();
        sm.angle = md.at("angle").get<int>();
        sm.distance = md.at("distance").get<double>();
        sm.covered = md.at("covered").get<int>();
        so.models.push_back(std::move(sm));
      }
      s.objects.push_back(std::move(so));
    }
    std::uint64_t bins = 1;
    for (int b : s.layout) {
      if (b <= 0) throw data_error(what + ": layout has a dimension of " + std::to_string(b) + " bins");
      bins *= static_cast<std::uint64_t>(b);
      if (bins > kMaxBins)
        throw data_error(what + ": layout has more than " + std::to_string(kMaxBins) + " bins in all");
    }
    return s;
  } catch (const Json::exception& e) {
    throw data_error(what + ": malformed manifest (" + std::string(e.what()) + ")");
  }
}

}  // namespace

std::vector<std::string> ModelStore::labels() const {
  std::vector<std::string> l;
  for (const auto& o : objects) l.push_back(o.label);
  return l;
}

std::size_t ModelStore::model_count() const {
  std::size_t n = 0;
  for (const auto& o : objects) n += o.models.size();
  return n;
}

int ModelStore::bins() const {
  if (layout.empty()) return 0;
  int n = 1;
  for (int b : layout) n *= b;
  return n;
}

const StoredObject* ModelStore::find(const std::string& label) const {
  for (const auto& o : objects)
    if (o.label == label) return &o;
  return nullptr;
}

std::string ModelStore::object_file(std::size_t index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 4) digits.insert(0, 4 - digits.size(), '0');
  return "objects/" + digits + ".bin";
}

Json ModelStore::manifest() const {
  Json objs = Json::array();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& o = objects[i];
    Json models = Json::array();
    for (const auto& m : o.models)
      models.push_back({{"sample", m.sample},
                        {"threshold", m.threshold},
                        {"angle", m.angle},
                        {"distance", m.distance},
                        {"covered", m.covered}});
    objs.push_back({{"label", o.label}, {"file", object_file(i)}, {"examples", o.examples}, {"models", models}});
  }
  return {{"format", kFormat},
          {"version", kStoreVersion},
          {"feature", feature},
          {"feature_source", feature_source},
          {"layout", layout},
          {"bins", bins()},
          {"metric", metric},
          {"physical_threshold", physical_threshold},
          {"viewing_angles", viewing_angles},
          {"labels", labels()},
          {"model_count", model_count()},
          {"objects", objs}};
}

void ModelStore::write_state(std::ostream& os) const {
  write_header(os, kStateMagic, kStoreVersion);
  bin::write_string(os, manifest().dump());
  for (const auto& o : objects) write_matrix(os, o.histograms);
}

ModelStore ModelStore::read_state(std::istream& is, const std::string& what) {
  return reading(what, [&] { return read_state_unchecked(is, what); });
}

ModelStore ModelStore::read_state_unchecked(std::istream& is, const std::string& what) {
  read_header(is, kStateMagic, kStoreVersion, what);
  Json m;
  try {
    m = Json::parse(bin::read_string(is));
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number past a double
    throw data_error(what + ": corrupt manifest (" + std::string(e.what()) + ")");
  }
  ModelStore s = from_manifest(m, what);
  for (auto& o : s.objects)
    o.histograms =
        read_matrix(is, static_cast<Eigen::Index>(o.models.size()), s.bins(), what + " (object '" + o.label + "')");
  if (is.peek() != std::char_traits<char>::eof()) throw data_error(what + ": unexpected bytes after the last object");
  return s;
}

void ModelStore::write_directory(const std::string& dir) const {
  const fs::path root(dir);
  // Refused before anything is written: a store that grows keeps what it had.
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (!objects[i].histograms.allFinite())
      throw data_error((root / object_file(i)).string() + ": object '" + objects[i].label +
                       "' has a histogram with a non-finite value; not written");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const fs::path path = root / object_file(i);
    const std::string bytes = object_bytes(objects[i]);
    if (read_bytes(path) != bytes) write_atomically(path, bytes);
  }
  write_atomically(root / "manifest.json", manifest().dump(1) + "\n");
}

ModelStore ModelStore::read_directory(const std::string& dir) {
  const fs::path root(dir);
  const fs::path mpath = root / "manifest.json";
  std::ifstream f(mpath);
  if (!f) throw data_error(mpath.string() + ": missing" + (fs::is_directory(root) ? "" : " (no such directory)"));
  Json m;
  try {
    m = Json::parse(f);
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number past a double
    throw data_error(mpath.string() + ": bad JSON (" + std::string(e.what()) + ")");
  }
  ModelStore s = from_manifest(m, mpath.string());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    auto& o = s.objects[i];
    const fs::path path = root / object_file(i);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw data_error(path.string() + ": missing (object '" + o.label + "' of " + mpath.string() + ")");
    const std::string what = path.string();
    reading(what, [&] {
      read_header(in, kObjectMagic, kStoreVersion, what);
      const std::string label = bin::read_string(in);
      if (label != o.label)
        throw data_error(what + ": holds object '" + label + "', the manifest says '" + o.label + "'");
      o.histograms = read_matrix(in, static_cast<Eigen::Index>(o.models.size()), s.bins(), what);
      if (in.peek() != std::char_traits<char>::eof()) throw data_error(what + ": unexpected bytes at the end");
      return 0;
    });
  }
  return s;
}

}  // namespace homesight::classifiers
