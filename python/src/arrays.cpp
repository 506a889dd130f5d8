#include "arrays.hpp"

#include <cstring>

namespace moshape::python {

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t axis = 0; axis < array.ndim(); ++axis) {
    if (axis > 0) text += ", ";
    text += std::to_string(array.shape(axis));
  }
  if (array.ndim() == 1) text += ",";
  return text + ")";
}

namespace {

[[noreturn]] void refuse(const std::string& function, const std::string& argument,
                         const std::string& problem) {
  throw py::value_error(function + ": " + argument + " " + problem);
}

}  // namespace

ArrayArgument array_argument(py::handle value, int rank, const std::string& function,
                             const std::string& argument, const std::string& expected) {
  if (value.is_none())
    refuse(function, argument, "is None; expected an array of shape " + expected);
  py::array given;
  try {
    given = py::array::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!given) {
    refuse(function, argument,
           "is a " + std::string(py::str(py::type::handle_of(value).attr("__name__"))) +
               " that numpy cannot read as an array; expected an array of shape " + expected);
  }
  const char kind = given.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
    refuse(function, argument,
           "has dtype " + std::string(py::str(given.dtype())) +
               "; expected real numbers (float64 in C order is read without a copy)");
  }
  if (given.ndim() != rank) {
    refuse(function, argument,
           "has shape " + shape_text(given) + "; expected a " + std::to_string(rank) +
               "-D array of shape " + expected);
  }
  ArrayArgument result;
  result.copied = !DoubleArray::check_(given);
  result.array =
      result.copied ? DoubleArray::ensure(given) : py::reinterpret_borrow<DoubleArray>(given);
  if (!result.array) throw py::error_already_set();
  return result;
}

int array_rank(py::handle value) {
  try {
    const py::array array = py::array::ensure(value);
    return array ? static_cast<int>(array.ndim()) : -1;
  } catch (const py::error_already_set&) {
    return -1;
  }
}

Vector vector_argument(py::handle value, Eigen::Index size, const std::string& function,
                       const std::string& argument, const std::string& expected) {
  const ArrayArgument read = array_argument(value, 1, function, argument, expected);
  if (read.dim(0) != size) {
    refuse(function, argument,
           "has shape " + shape_text(read.array) + "; expected shape " + expected + ", (" +
               std::to_string(size) + ",) here");
  }
  Vector vector(size);
  std::memcpy(vector.data(), read.data(), static_cast<std::size_t>(size) * sizeof(double));
  return vector;
}

std::vector<bool> maximise_flags(py::handle maximise, Eigen::Index objectives,
                                 const std::string& function) {
  if (py::isinstance<py::bool_>(maximise)) {
    return std::vector<bool>(static_cast<std::size_t>(objectives), maximise.cast<bool>());
  }
  py::array flags;
  try {
    flags = py::array::ensure(maximise);
  } catch (const py::error_already_set&) {
  }
  if (!flags || flags.ndim() != 1 || flags.dtype().kind() != 'b' || flags.shape(0) != objectives) {
    throw py::value_error(function + ": maximise is " + std::string(py::repr(maximise)) +
                          "; expected a bool, or one bool per objective (" +
                          std::to_string(objectives) + " here)");
  }
  std::vector<bool> result;
  for (const py::handle flag : maximise)
    result.push_back(flag.cast<bool>());
  return result;
}

MinimisedPoints::MinimisedPoints(const ArrayArgument& points, const std::vector<bool>& maximise)
    : data_(points.data()), rows_(points.dim(0)), cols_(points.dim(1)) {
  bool any = false;
  for (const bool flag : maximise)
    any = any || flag;
  if (!any) return;
  flipped_ = rows_of(points);
  for (Eigen::Index column = 0; column < cols_; ++column) {
    if (maximise[static_cast<std::size_t>(column)]) flipped_.col(column) *= -1.0;
  }
  data_ = flipped_.data();
}

void flip_maximised(Vector& point, const std::vector<bool>& maximise) {
  for (Eigen::Index k = 0; k < point.size(); ++k) {
    if (maximise[static_cast<std::size_t>(k)]) point[k] = -point[k];
  }
}

py::array_t<double> to_numpy(const ObjectiveMatrix& matrix) {
  py::array_t<double> array(
      {static_cast<py::ssize_t>(matrix.rows()), static_cast<py::ssize_t>(matrix.cols())});
  if (matrix.size() > 0) {
    std::memcpy(array.mutable_data(), matrix.data(),
                static_cast<std::size_t>(matrix.size()) * sizeof(double));
  }
  return array;
}

py::array_t<double> to_numpy(const Vector& vector) {
  py::array_t<double> array(static_cast<py::ssize_t>(vector.size()));
  if (vector.size() > 0) {
    std::memcpy(array.mutable_data(), vector.data(),
                static_cast<std::size_t>(vector.size()) * sizeof(double));
  }
  return array;
}

py::array_t<std::int64_t> to_numpy(const std::vector<std::size_t>& indices) {
  py::array_t<std::int64_t> array(static_cast<py::ssize_t>(indices.size()));
  std::int64_t* out = array.mutable_data();
  for (std::size_t i = 0; i < indices.size(); ++i)
    out[i] = static_cast<std::int64_t>(indices[i]);
  return array;
}

py::array_t<double> rows_to_numpy(const std::vector<Vector>& rows) {
  const py::ssize_t cols = rows.empty() ? 0 : static_cast<py::ssize_t>(rows.front().size());
  py::array_t<double> array({static_cast<py::ssize_t>(rows.size()), cols});
  double* out = array.mutable_data();
  for (const Vector& row : rows) {
    std::memcpy(out, row.data(), static_cast<std::size_t>(cols) * sizeof(double));
    out += cols;
  }
  return array;
}

}  // namespace moshape::python
