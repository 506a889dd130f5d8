#pragma once
/// \file
/// A small binary format for saved state (checkpoints): fixed-width little-endian integers and
/// IEEE doubles in the machine's own byte order (x86-64 writes and reads little-endian), sizes
/// before every sequence, so a reader knows how much to expect. A reader names its source and
/// the byte offset when the data ends early or a size is implausible, so a truncated or foreign
/// file is refused, never half-read into a state.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// Writes values to a stream (binary mode).
class BinaryWriter {
 public:
  /// Writes to `out`, which must outlive the writer.
  explicit BinaryWriter(std::ostream& out) : out_(out) {}
  void u64(std::uint64_t value);                              ///< 8 bytes
  void f64(double value);                                     ///< 8 bytes, bit pattern kept
  void text(const std::string& value);                        ///< size, then bytes
  void vector(const Vector& value);                           ///< size, then values
  void matrix(const ObjectiveMatrix& value);                  ///< rows, cols, row-major values
  void samples(const SampleMatrix& value);                    ///< rows, cols, row-major values
  void vectors(const std::vector<Vector>& values);            ///< count, then each
  void sample_sets(const std::vector<SampleMatrix>& values);  ///< count, then each
  void u64s(const std::vector<std::uint64_t>& values);        ///< count, then each
  void f64s(const std::vector<double>& values);               ///< count, then each

 private:
  std::ostream& out_;
};

/// Reads what BinaryWriter wrote, in the same order. Every read throws InvalidArgument naming
/// the source and the byte offset when the stream ends early or a size is above `max_elements`.
class BinaryReader {
 public:
  /// Reads `in` (which must outlive the reader); `source` names it in messages; no size read may
  /// exceed `max_elements`.
  BinaryReader(std::istream& in, std::string source, std::uint64_t max_elements = 1ull << 32)
      : in_(in), source_(std::move(source)), max_(max_elements) {}
  std::uint64_t u64();                      ///< see BinaryWriter
  double f64();                             ///< see BinaryWriter
  std::string text();                       ///< see BinaryWriter
  Vector vector();                          ///< see BinaryWriter
  ObjectiveMatrix matrix();                 ///< see BinaryWriter
  SampleMatrix samples();                   ///< see BinaryWriter
  std::vector<Vector> vectors();            ///< see BinaryWriter
  std::vector<SampleMatrix> sample_sets();  ///< see BinaryWriter
  std::vector<std::uint64_t> u64s();        ///< see BinaryWriter
  std::vector<double> f64s();               ///< see BinaryWriter
  /// Throws InvalidArgument "<source>: at byte <offset>: <what>".
  [[noreturn]] void fail(const std::string& what) const;
  const std::string& source() const { return source_; }  ///< as messages name it

 private:
  void read(void* into, std::size_t bytes, const char* what);
  std::uint64_t size(const char* what);

  std::istream& in_;
  std::string source_;
  std::uint64_t max_;
  std::uint64_t offset_ = 0;
};

}  // namespace moshape
