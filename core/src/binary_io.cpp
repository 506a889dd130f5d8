#include <moshape/core/binary_io.hpp>

#include <cstring>
#include <istream>
#include <ostream>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

template <class Matrix>
void write_matrix(BinaryWriter& out, const Matrix& value) {
  out.u64(static_cast<std::uint64_t>(value.rows()));
  out.u64(static_cast<std::uint64_t>(value.cols()));
  for (Eigen::Index r = 0; r < value.rows(); ++r) {
    for (Eigen::Index c = 0; c < value.cols(); ++c)
      out.f64(value(r, c));
  }
}

}  // namespace

void BinaryWriter::u64(std::uint64_t value) {
  out_.write(reinterpret_cast<const char*>(&value), sizeof value);
}

void BinaryWriter::f64(double value) {
  out_.write(reinterpret_cast<const char*>(&value), sizeof value);
}

void BinaryWriter::text(const std::string& value) {
  u64(value.size());
  out_.write(value.data(), static_cast<std::streamsize>(value.size()));
}

void BinaryWriter::vector(const Vector& value) {
  u64(static_cast<std::uint64_t>(value.size()));
  out_.write(reinterpret_cast<const char*>(value.data()),
             static_cast<std::streamsize>(value.size() * sizeof(double)));
}

void BinaryWriter::matrix(const ObjectiveMatrix& value) {
  write_matrix(*this, value);
}

void BinaryWriter::samples(const SampleMatrix& value) {
  write_matrix(*this, value);
}

void BinaryWriter::vectors(const std::vector<Vector>& values) {
  u64(values.size());
  for (const Vector& value : values)
    vector(value);
}

void BinaryWriter::sample_sets(const std::vector<SampleMatrix>& values) {
  u64(values.size());
  for (const SampleMatrix& value : values)
    samples(value);
}

void BinaryWriter::u64s(const std::vector<std::uint64_t>& values) {
  u64(values.size());
  for (std::uint64_t value : values)
    u64(value);
}

void BinaryWriter::f64s(const std::vector<double>& values) {
  u64(values.size());
  for (double value : values)
    f64(value);
}

void BinaryReader::fail(const std::string& what) const {
  throw InvalidArgument(source_ + ": at byte " + std::to_string(offset_) + ": " + what);
}

void BinaryReader::read(void* into, std::size_t bytes, const char* what) {
  in_.read(static_cast<char*>(into), static_cast<std::streamsize>(bytes));
  if (static_cast<std::size_t>(in_.gcount()) != bytes) {
    fail(std::string("the data ends inside ") + what + "; the file is truncated");
  }
  offset_ += bytes;
}

std::uint64_t BinaryReader::size(const char* what) {
  const std::uint64_t value = u64();
  if (value > max_) {
    fail(std::string(what) + " size " + std::to_string(value) + " is implausible (at most " +
         std::to_string(max_) + "); the file is damaged or not of this kind");
  }
  return value;
}

std::uint64_t BinaryReader::u64() {
  std::uint64_t value = 0;
  read(&value, sizeof value, "an integer");
  return value;
}

double BinaryReader::f64() {
  double value = 0.0;
  read(&value, sizeof value, "a number");
  return value;
}

std::string BinaryReader::text() {
  std::string value(size("text"), '\0');
  if (!value.empty()) read(value.data(), value.size(), "a text");
  return value;
}

Vector BinaryReader::vector() {
  Vector value(static_cast<Eigen::Index>(size("vector")));
  if (value.size() > 0) {
    read(value.data(), static_cast<std::size_t>(value.size()) * sizeof(double), "a vector");
  }
  return value;
}

ObjectiveMatrix BinaryReader::matrix() {
  const auto rows = static_cast<Eigen::Index>(size("matrix rows"));
  const auto cols = static_cast<Eigen::Index>(size("matrix columns"));
  if (static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) > max_)
    fail("a matrix of " + std::to_string(rows) + " x " + std::to_string(cols) + " is implausible");
  ObjectiveMatrix value(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c)
      value(r, c) = f64();
  }
  return value;
}

SampleMatrix BinaryReader::samples() {
  return matrix();  // the same row-major matrix type
}

std::vector<Vector> BinaryReader::vectors() {
  std::vector<Vector> values(size("vector list"));
  for (Vector& value : values)
    value = vector();
  return values;
}

std::vector<SampleMatrix> BinaryReader::sample_sets() {
  std::vector<SampleMatrix> values(size("sample list"));
  for (SampleMatrix& value : values)
    value = samples();
  return values;
}

std::vector<std::uint64_t> BinaryReader::u64s() {
  std::vector<std::uint64_t> values(size("integer list"));
  for (std::uint64_t& value : values)
    value = u64();
  return values;
}

std::vector<double> BinaryReader::f64s() {
  std::vector<double> values(size("number list"));
  for (double& value : values)
    value = f64();
  return values;
}

}  // namespace moshape
