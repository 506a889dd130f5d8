// The indicators on numpy arrays: hypervolume and contributions, kNN entropy (one set or a
// batch), non-dominated sorting, IGD, IGD+, additive epsilon and the benchmark point sets. Each
// reads C-contiguous float64 input in place and computes with the GIL released.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <moshape/core/benchmark_sets.hpp>
#include <moshape/core/entropy.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/indicators.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/random.hpp>

#include "arrays.hpp"
#include "bindings.hpp"

namespace moshape::python {
namespace {

constexpr const char* points_shape = "(n points, m objectives)";

// Points, a reference point and `maximise`, read and turned into the minimised sense.
struct HypervolumeInput {
  ArrayArgument points;
  std::vector<bool> maximise;
  Vector reference;
};

HypervolumeInput hypervolume_input(py::handle points, py::handle reference, py::handle maximise,
                                   const std::string& function) {
  HypervolumeInput input{array_argument(points, 2, function, "points", points_shape), {}, {}};
  const Eigen::Index m = input.points.dim(1);
  input.maximise = maximise_flags(maximise, m, function);
  input.reference = vector_argument(reference, m, function, "reference", "(m objectives,)");
  flip_maximised(input.reference, input.maximise);
  return input;
}

double hypervolume_of(py::handle points, py::handle reference, py::handle maximise) {
  const HypervolumeInput input = hypervolume_input(points, reference, maximise, "hypervolume");
  const MinimisedPoints minimised(input.points, input.maximise);
  py::gil_scoped_release release;
  return hypervolume(minimised.view(), input.reference);
}

py::array_t<double> contributions_of(py::handle points, py::handle reference, py::handle maximise) {
  const HypervolumeInput input =
      hypervolume_input(points, reference, maximise, "hypervolume_contributions");
  const MinimisedPoints minimised(input.points, input.maximise);
  Vector contributions;
  {
    py::gil_scoped_release release;
    contributions = hypervolume_contributions(minimised.view(), input.reference);
  }
  return to_numpy(contributions);
}

py::object entropy_of(py::handle samples, int k, const std::string& estimator, double floor) {
  EntropySettings settings;
  settings.k = k;
  settings.estimator = entropy_estimator_from_string(estimator);
  settings.floor = floor;
  settings.validate();
  const int rank = array_rank(samples);
  if (rank != 3) {
    const ArrayArgument set = array_argument(samples, 2, "entropy", "samples",
                                             "(N samples, d features), or a batch (S, N, d)");
    double estimate = 0.0;
    {
      py::gil_scoped_release release;
      estimate = knn_entropy(rows_of(set), settings);
    }
    return py::float_(estimate);
  }
  const ArrayArgument sets = array_argument(samples, 3, "entropy", "samples", "(S sets, N, d)");
  const py::ssize_t count = sets.dim(0);
  const py::ssize_t n = sets.dim(1);
  const py::ssize_t d = sets.dim(2);
  py::array_t<double> estimates(count);
  double* out = estimates.mutable_data();
  {
    py::gil_scoped_release release;
    EntropyWorkspace workspace;
    for (py::ssize_t s = 0; s < count; ++s)
      out[s] = workspace.estimate(SampleView(sets.data() + s * n * d, n, d), settings);
  }
  return estimates;
}

// Non-dominated sorting and its kin, in the minimised sense after `maximise`.
template <class Function>
auto sorted(py::handle points, py::handle maximise, const std::string& function, Function sort) {
  const ArrayArgument read = array_argument(points, 2, function, "points", points_shape);
  const MinimisedPoints minimised(read, maximise_flags(maximise, read.dim(1), function));
  py::gil_scoped_release release;
  return sort(minimised.view());
}

using Distance = double (*)(ObjectiveView, ObjectiveView);

double distance_indicator(py::handle approximation, py::handle reference_set, py::handle maximise,
                          const std::string& function, Distance indicator) {
  const ArrayArgument approx =
      array_argument(approximation, 2, function, "approximation", points_shape);
  const ArrayArgument reference =
      array_argument(reference_set, 2, function, "reference_set", points_shape);
  const std::vector<bool> flags = maximise_flags(maximise, approx.dim(1), function);
  if (reference.dim(1) != approx.dim(1)) {
    throw py::value_error(function + ": reference_set has shape " + shape_text(reference.array) +
                          " but approximation has " + std::to_string(approx.dim(1)) +
                          " objectives; expected the same number of columns");
  }
  const MinimisedPoints a(approx, flags);
  const MinimisedPoints z(reference, flags);
  py::gil_scoped_release release;
  return indicator(a.view(), z.view());
}

py::array_t<double> generate_set(const std::string& kind, Eigen::Index n, Eigen::Index m,
                                 std::uint64_t seed) {
  ObjectiveMatrix points;
  {
    py::gil_scoped_release release;
    Engine engine = make_engine(seed);
    points = point_set_of_kind(kind, n, m, engine);
  }
  return to_numpy(points);
}

// The same kernels timed inside C++ (no Python between calls): what benchmarks/
// python_bindings.py measures the bindings' overhead against. Seconds per call, median of
// `rounds` rounds of `calls` calls each.
template <class Kernel>
double median_seconds_per_call(std::size_t rounds, std::size_t calls, Kernel kernel) {
  if (rounds == 0 || calls == 0) throw py::value_error("rounds and calls must be >= 1");
  std::vector<double> seconds;
  py::gil_scoped_release release;
  volatile double sink = 0.0;
  for (std::size_t r = 0; r < rounds; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t c = 0; c < calls; ++c)
      sink = sink + kernel();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    seconds.push_back(elapsed.count() / static_cast<double>(calls));
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

double time_hypervolume(py::handle points, py::handle reference, std::size_t rounds,
                        std::size_t calls) {
  const HypervolumeInput input =
      hypervolume_input(points, reference, py::bool_(false), "_time_hypervolume");
  const RowMajorView view = rows_of(input.points);
  return median_seconds_per_call(rounds, calls, [&] { return hypervolume(view, input.reference); });
}

double time_entropy_batch(py::handle samples, int k, std::size_t rounds, std::size_t calls) {
  const ArrayArgument sets = array_argument(samples, 3, "_time_entropy", "samples", "(S, N, d)");
  EntropySettings settings;
  settings.k = k;
  EntropyWorkspace workspace;
  const py::ssize_t n = sets.dim(1);
  const py::ssize_t d = sets.dim(2);
  return median_seconds_per_call(rounds, calls, [&] {
    double sum = 0.0;
    for (py::ssize_t s = 0; s < sets.dim(0); ++s)
      sum += workspace.estimate(SampleView(sets.data() + s * n * d, n, d), settings);
    return sum;
  });
}

constexpr const char* maximise_doc =
    "maximise: False (every objective minimised), True (every objective maximised), or one "
    "bool per objective. When any objective is maximised the points are copied once with those "
    "columns negated; otherwise a C-contiguous float64 array is read in place, without a copy "
    "(other arrays are converted once).";

}  // namespace

void bind_indicators(py::module_& m) {
  m.def("hypervolume", &hypervolume_of, py::arg("points"), py::arg("reference"),
        py::arg("maximise") = false,
        (std::string("Exact hypervolume of a point set (rows of `points`, an (n, m) array) with "
                     "respect to `reference` (m values). Points that do not strictly dominate "
                     "the reference contribute nothing; duplicates and dominated points are "
                     "handled. Any m >= 1.\n\n") +
         maximise_doc + "\n\nRaises ValueError for a wrong dtype, rank or shape, or NaN.")
            .c_str());
  m.def("hypervolume_contributions", &contributions_of, py::arg("points"), py::arg("reference"),
        py::arg("maximise") = false,
        (std::string("Each point's exclusive contribution HV(all) - HV(all but that point), an "
                     "(n,) array; duplicates contribute 0.\n\n") +
         maximise_doc)
            .c_str());
  m.def("entropy", &entropy_of, py::arg("samples"), py::arg("k") = 5,
        py::arg("estimator") = "proxy", py::arg("floor") = 1e-12,
        "kNN entropy of a sample set (an (N, d) array) -> float, or of a batch of equally "
        "sized sets (an (S, N, d) array) -> an (S,) array, one estimate per set.\n\n"
        "estimator: 'proxy' (the paper's (1/N) sum log(eps_n + floor), eps_n the distance to "
        "the k-th nearest other sample; 0 when N <= k) or 'kl' (Kozachenko-Leonenko). A "
        "C-contiguous float64 array is read in place; each set of a batch is viewed in the "
        "batch's buffer.");
  m.def(
      "non_dominated_sort",
      [](py::handle points, py::handle maximise) {
        const auto fronts = sorted(points, maximise, "non_dominated_sort",
                                   [](ObjectiveView v) { return non_dominated_sort(v); });
        py::list result;
        for (const auto& front : fronts)
          result.append(to_numpy(front));
        return result;
      },
      py::arg("points"), py::arg("maximise") = false,
      (std::string("Fronts of non-dominated sorting: a list of int64 index arrays, the first "
                   "the non-dominated points, the next the non-dominated rest, ... (ascending "
                   "indices in each).\n\n") +
       maximise_doc)
          .c_str());
  m.def(
      "non_domination_ranks",
      [](py::handle points, py::handle maximise) {
        return to_numpy(sorted(points, maximise, "non_domination_ranks",
                               [](ObjectiveView v) { return non_domination_ranks(v); }));
      },
      py::arg("points"), py::arg("maximise") = false,
      "The index of the front holding each point (0 = non-dominated), an int64 (n,) array.");
  m.def(
      "non_dominated_indices",
      [](py::handle points, py::handle maximise) {
        return to_numpy(sorted(points, maximise, "non_dominated_indices",
                               [](ObjectiveView v) { return non_dominated_indices(v); }));
      },
      py::arg("points"), py::arg("maximise") = false,
      "Indices (ascending, int64) of the points no other point dominates; duplicates are all "
      "kept.");
  m.def(
      "igd",
      [](py::handle a, py::handle z, py::handle maximise) {
        return distance_indicator(a, z, maximise, "igd", &igd);
      },
      py::arg("approximation"), py::arg("reference_set"), py::arg("maximise") = false,
      "Inverted generational distance: the mean Euclidean distance from each reference_set "
      "point to its nearest approximation point.");
  m.def(
      "igd_plus",
      [](py::handle a, py::handle z, py::handle maximise) {
        return distance_indicator(a, z, maximise, "igd_plus", &igd_plus);
      },
      py::arg("approximation"), py::arg("reference_set"), py::arg("maximise") = false,
      "IGD+ (Ishibuchi et al. 2015): as IGD, counting only the amounts by which an "
      "approximation point is worse.");
  m.def(
      "additive_epsilon",
      [](py::handle a, py::handle z, py::handle maximise) {
        return distance_indicator(a, z, maximise, "additive_epsilon", &additive_epsilon);
      },
      py::arg("approximation"), py::arg("reference_set"), py::arg("maximise") = false,
      "Additive epsilon indicator: the smallest amount by which the approximation, shifted, "
      "weakly dominates every reference_set point.");
  m.def("_time_hypervolume", &time_hypervolume, py::arg("points"), py::arg("reference"),
        py::arg("rounds"), py::arg("calls"),
        "Benchmarks only: median seconds per hypervolume call timed inside C++.");
  m.def("_time_entropy", &time_entropy_batch, py::arg("samples"), py::arg("k"), py::arg("rounds"),
        py::arg("calls"),
        "Benchmarks only: median seconds per batch of entropy estimates timed inside C++.");
  m.def("generate", &generate_set, py::arg("kind"), py::arg("n"), py::arg("m"), py::arg("seed") = 1,
        "n points of m values, reproducible from `seed`, as `moshape generate` draws them: "
        "'sphere' (mutually non-dominated points on the concave unit-sphere front, the "
        "hypervolume benchmark input), 'gaussian' (N(0, 1)) or 'uniform' (U[0, 1)).");
}

}  // namespace moshape::python
