// A reader of PCL's organised PCD files (v0.7, DATA binary or binary_compressed), for the
// tests only: the clouds PCL made from real captures are the oracle of depth to points.
// binary_compressed is LZF (Lehmann's liblzf format) of the fields one after another.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sartor::scan::test {

/// LZF decompression (liblzf's lzf_decompress): a control byte below 32 starts a run of
/// ctrl + 1 literal bytes; above, a back reference of length (ctrl >> 5) + 2 (7 extends with
/// the next byte) at offset ((ctrl & 31) << 8 | next byte) + 1 back.
inline std::vector<std::uint8_t> lzfDecompress(const std::uint8_t* in, std::size_t inSize, std::size_t outSize) {
  std::vector<std::uint8_t> out;
  out.reserve(outSize);
  std::size_t i = 0;
  while (i < inSize) {
    const unsigned ctrl = in[i++];
    if (ctrl < 32) {
      const std::size_t n = ctrl + 1;
      if (i + n > inSize) throw std::runtime_error("LZF: literal run past the input");
      out.insert(out.end(), in + i, in + i + n);
      i += n;
    } else {
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (i >= inSize) throw std::runtime_error("LZF: truncated length");
        len += in[i++];
      }
      if (i >= inSize) throw std::runtime_error("LZF: truncated reference");
      const std::size_t back = ((ctrl & 31u) << 8) + in[i++] + 1;
      if (back > out.size()) throw std::runtime_error("LZF: reference before the start");
      std::size_t from = out.size() - back;
      for (std::size_t k = 0; k < len + 2; ++k) out.push_back(out[from + k]);
    }
  }
  if (out.size() != outSize) throw std::runtime_error("LZF: " + std::to_string(out.size()) + " bytes, expected " + std::to_string(outSize));
  return out;
}

/// An organised PCD's x, y, z (as stored: metres for PCL's clouds; NaN where no return).
struct PcdCloud {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> points;
};

inline PcdCloud readPcdXyz(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<std::string> fields;
  std::vector<int> sizes, counts;
  std::string data;
  PcdCloud cloud;
  std::size_t nPoints = 0;
  for (std::string line; data.empty() && std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "FIELDS") {
      for (std::string f; words >> f;) fields.push_back(f);
    } else if (key == "SIZE") {
      for (int s; words >> s;) sizes.push_back(s);
    } else if (key == "COUNT") {
      for (int c; words >> c;) counts.push_back(c);
    } else if (key == "WIDTH") {
      words >> cloud.width;
    } else if (key == "HEIGHT") {
      words >> cloud.height;
    } else if (key == "POINTS") {
      words >> nPoints;
    } else if (key == "DATA") {
      words >> data;
    }
  }
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (fields.size() < 3 || fields[0] != "x" || fields[1] != "y" || fields[2] != "z" || sizes.size() != fields.size() ||
      sizes[0] != 4 || nPoints != static_cast<std::size_t>(cloud.width) * cloud.height) {
    throw std::runtime_error(file.string() + ": not an organised x y z float PCD");
  }
  std::size_t pointBytes = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) pointBytes += static_cast<std::size_t>(sizes[f]) * counts[f];
  const std::vector<std::uint8_t> rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::uint8_t> raw;
  cloud.points.resize(nPoints);
  if (data == "binary_compressed") {
    if (rest.size() < 8) throw std::runtime_error(file.string() + ": truncated");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, rest.data(), 4);
    std::memcpy(&uncompressed, rest.data() + 4, 4);
    if (compressed + 8ull > rest.size() || uncompressed != pointBytes * nPoints) throw std::runtime_error(file.string() + ": bad sizes");
    raw = lzfDecompress(rest.data() + 8, compressed, uncompressed);
    // Fields one after another: all x, then all y, then all z, ...
    for (int axis = 0; axis < 3; ++axis) {
      const std::uint8_t* base = raw.data() + static_cast<std::size_t>(axis) * 4 * nPoints;
      for (std::size_t i = 0; i < nPoints; ++i) std::memcpy(&cloud.points[i][axis], base + 4 * i, 4);
    }
  } else if (data == "binary") {
    if (rest.size() < pointBytes * nPoints) throw std::runtime_error(file.string() + ": truncated");
    for (std::size_t i = 0; i < nPoints; ++i) std::memcpy(cloud.points[i].data(), rest.data() + i * pointBytes, 12);
  } else {
    throw std::runtime_error(file.string() + ": DATA " + data + " not read here");
  }
  return cloud;
}

}  // namespace sartor::scan::test
