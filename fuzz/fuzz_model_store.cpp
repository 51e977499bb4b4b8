// The classifier-file loaders (plugins/classifiers/src): the first byte chooses what the rest is:
//   0  a classifiers.knn state stream → ModelStore::read_state
//   1  a classifiers.mlp state stream → MlpModel::read
//   2  a model store directory: manifest.json and objects/0000.bin separated by "\n@@\n"
//      → ModelStore::read_directory
// Every failure must be a data Error; a store that loads must write and read back equal.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <sstream>
#include <string>

#include "fuzz_util.h"
#include "homesight/error.h"
#include "algorithms/mlp_model.h"
#include "algorithms/model_store.h"

using namespace homesight;
using namespace homesight::classifiers;

namespace {

void check_store(const ModelStore& s) {
  std::ostringstream os;
  s.write_state(os);
  std::istringstream is(os.str());
  const ModelStore again = ModelStore::read_state(is, "round trip");
  if (again.labels() != s.labels() || again.model_count() != s.model_count() || again.bins() != s.bins())
    fuzz::fail("a model store changed through write_state/read_state");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int mode = data[0] % 3;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (mode == 0) {
      std::istringstream is(bytes);
      check_store(ModelStore::read_state(is, "classifiers.knn state"));
    } else if (mode == 1) {
      std::istringstream is(bytes);
      const MlpModel m = MlpModel::read(is, 0, "classifiers.mlp state");
      std::ostringstream os;
      m.write(os);
      std::istringstream again(os.str());
      (void)MlpModel::read(again, 0, "round trip");
    } else {
      const auto dir = fuzz::scratch() / "store";
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
      const auto parts = fuzz::split(bytes, "\n@@\n", 2);
      fuzz::write_scratch("store/manifest.json", parts[0]);
      fuzz::write_scratch("store/objects/0000.bin", parts[1]);
      check_store(ModelStore::read_directory(dir.string()));
    }
  } catch (const Error& e) {
    if (e.category() != ErrorCategory::Data) fuzz::fail("not a data error: " + e.describe());
  } catch (const std::exception& e) {
    fuzz::fail(std::string("foreign exception: ") + e.what());
  }
  return 0;
}
