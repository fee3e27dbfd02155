#include "escapade/io/npy.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace escapade {

namespace {

void check_count(std::size_t count, const std::vector<std::size_t>& shape) {
  if (shape.empty()) throw std::invalid_argument("npy: an array needs at least one dimension");
  std::size_t n = 1;
  for (std::size_t d : shape) n *= d;
  if (n != count)
    throw std::invalid_argument("npy: " + std::to_string(count) + " elements do not fill shape of " +
                                std::to_string(n));
}

}  // namespace

std::string npy_header(const std::string& descr, const std::vector<std::size_t>& shape) {
  if (shape.empty()) throw std::invalid_argument("npy: an array needs at least one dimension");
  std::string dims;
  for (std::size_t i = 0; i < shape.size(); ++i) dims += (i ? ", " : "") + std::to_string(shape[i]);
  if (shape.size() == 1) dims += ",";
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  // magic (6) + version (2) + length (2) + dict + padding + '\n' = a multiple of 64.
  const std::size_t prefix = 10, unpadded = prefix + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  if (dict.size() > 65535) throw std::invalid_argument("npy: header too long for format version 1.0");
  std::string header = "\x93NUMPY";
  header += char(1);
  header += char(0);
  header += char(dict.size() & 0xff);
  header += char((dict.size() >> 8) & 0xff);
  return header + dict;
}

void write_npy(std::ostream& out, const std::uint8_t* data, std::size_t count, const std::vector<std::size_t>& shape) {
  check_count(count, shape);
  const std::string header = npy_header("|u1", shape);
  out.write(header.data(), std::streamsize(header.size()));
  out.write(reinterpret_cast<const char*>(data), std::streamsize(count));
}

void write_npy(std::ostream& out, const double* data, std::size_t count, const std::vector<std::size_t>& shape) {
  check_count(count, shape);
  const std::string header = npy_header("<f8", shape);
  out.write(header.data(), std::streamsize(header.size()));
  // Byte by byte from the bit pattern: little-endian whatever the host's order.
  char buffer[8 * 512];
  for (std::size_t first = 0; first < count; first += 512) {
    const std::size_t n = std::min<std::size_t>(512, count - first);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, data + first + i, sizeof bits);
      for (int b = 0; b < 8; ++b) buffer[8 * i + std::size_t(b)] = char((bits >> (8 * b)) & 0xff);
    }
    out.write(buffer, std::streamsize(8 * n));
  }
}

}  // namespace escapade
