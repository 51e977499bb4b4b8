#pragma once
// The header of a PCD file (pointclouds.org's PCD v0.7 format), parsed and checked by us. It is
// the only reading of the header: the body decoder (pcd.cpp) lays the data out by it, so no
// second parser (PCL's, which reads keys by prefix and acts on each line as it goes) can see a
// different file than the one checked here.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace homesight::io::pcd {

struct Header {
  enum class Data { Ascii, Binary, BinaryCompressed };
  std::vector<std::string> fields;
  std::vector<int> sizes, counts;  // bytes per element; elements per field
  std::vector<char> types;         // 'I' signed, 'U' unsigned, 'F' floating point
  std::uint64_t width = 0, height = 0, points = 0;
  Data data = Data::Ascii;
  std::uint64_t data_offset = 0;  // first byte after the DATA line
  std::uint64_t file_size = 0;
  std::uint32_t compressed_bytes = 0;  // binary_compressed: the LZF block's length (after its 8-byte prefix)
  int header_lines = 0;                // lines up to and including DATA (ascii errors count from here)

  std::size_t point_bytes() const;  // one point, packed as in the file
  std::uint64_t raw_bytes() const { return points * point_bytes(); }
  int field(const std::string& name) const;  // index, or -1
};

// Throws the data Error for a malformed PCD file: "corrupt PCD file PATH: WHY".
[[noreturn]] void corrupt(const std::string& path, const std::string& why);

// Parses and checks the header of `path`, and that the file is long enough for what it promises
// (binary), or that its compressed block can unpack to it (binary_compressed). Ascii bodies are
// checked line by line as they are decoded. Refuses, under an address-space limit (`homesight
// run --max-memory`), a cloud that cannot fit in what is left. Throws a data Error naming the file.
Header read_header(const std::string& path);

}  // namespace homesight::io::pcd
