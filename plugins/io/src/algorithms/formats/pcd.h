#pragma once
// PCD files: loading into the Frame's XYZRGBA cloud (header and body decoded by us, because
// PCL 1.13 crashes or allocates without bound on some corrupt files) and writing atomically.
#include <string>

#include "homesight/types/frame.h"

namespace homesight::io::pcd {

// Reads a PCD file with float x y z and optional rgb/rgba (either packing) into XYZRGBA.
// Colour is kept; alpha is 255 unless the file stores rgba. Throws a data Error naming the
// file when it is missing, truncated or malformed.
Frame::Cloud::Ptr load(const std::string& path);

enum class Format { BinaryCompressed, Binary, Ascii };
Format parse_format(const std::string& name);  // "binary_compressed" | "binary" | "ascii"

// The bytes of `cloud` as a PCD file in `format`, exactly as PCL's writers make them.
std::string encode(const Frame::Cloud& cloud, Format format);
// Writes `cloud` to `path` atomically (temp file, fsync, rename); a failed write is a data Error
// naming `path` and the OS's reason.
void save(const std::string& path, const Frame::Cloud& cloud, Format format);

}  // namespace homesight::io::pcd
