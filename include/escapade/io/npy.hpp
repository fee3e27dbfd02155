#pragma once
// Arrays in NumPy's .npy format, version 1.0: the magic "\x93NUMPY", version bytes 1 0, a
// little-endian 16-bit header length, then the header, a Python dict literal such as
// {'descr': '|u1', 'fortran_order': False, 'shape': (401, 401), } padded with spaces and ended
// by a newline so that the data start at a multiple of 64 bytes; then the data in C order.
// numpy.load reads them as they are; doubles are written little-endian ('<f8') on any host.
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace escapade {

// The complete header (magic to newline) for an array of this dtype descriptor and shape; a
// shape of one dimension is written (n,). Throws std::invalid_argument for an empty shape.
std::string npy_header(const std::string& descr, const std::vector<std::size_t>& shape);

// Write one array; the element count must be the product of the shape (else
// std::invalid_argument, before anything is written). Stream errors are left in the stream's
// state for the caller (AtomicFile::commit reports them).
void write_npy(std::ostream& out, const std::uint8_t* data, std::size_t count, const std::vector<std::size_t>& shape);
void write_npy(std::ostream& out, const double* data, std::size_t count, const std::vector<std::size_t>& shape);

inline void write_npy(std::ostream& out, const std::vector<std::uint8_t>& data, const std::vector<std::size_t>& shape) {
  write_npy(out, data.data(), data.size(), shape);
}
inline void write_npy(std::ostream& out, const std::vector<double>& data, const std::vector<std::size_t>& shape) {
  write_npy(out, data.data(), data.size(), shape);
}

}  // namespace escapade
