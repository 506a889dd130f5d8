#pragma once
/// \file
/// Escape from the local optimum of a rover scenario: whether a trial's final front holds a
/// member that is paid by a "far" POI. The rover domain offers it as a trial outcome
/// (registry.hpp), which a report gives as a rate over a configuration's seeds with a Wilson
/// score interval (statistics.hpp).
///
/// The far POIs of a scenario are those whose name starts with "far" (exp1-wall.yaml and its
/// difficulty sweep name the POIs behind the wall far-a and far-b); a scenario without such POIs
/// has no escape rate. A member is paid by a POI when the POI pays at least once in the member's
/// episode: the POIs' payments are recomputed from the member's path in trajectories.csv by the
/// rover library's own reward rule (RoverWorld::reward, one POI at a time), so "paid" means
/// exactly what the objectives count: `coupling` rovers strictly within `radius` at a step of the
/// POI's window (one-time POIs: the first such step).

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/core/types.hpp>
#include <moshape/problems/rover/scenario.hpp>

namespace moshape {

/// Whether a POI counts as far: its name starts with "far".
bool is_far_poi(const rover::Poi& poi);
/// Indices of the far POIs of `scenario`, ascending.
std::vector<std::size_t> far_pois(const rover::RoverScenario& scenario);

/// What each POI pays over one episode whose positions are `positions`: (steps + 1) x 2R, row t =
/// every rover's (x, y) before move t, row `steps` the final ones (RoverProblem::trajectory,
/// rover::simulate, trajectories.csv). POI payments at step t are for row t + 1. One value per
/// POI, in scenario order. Throws InvalidArgument when the matrix has the wrong shape.
std::vector<double> poi_payouts(const rover::RoverScenario& scenario,
                                const SampleMatrix& positions);

/// The paths of trajectories.csv (member,step,rover,x,y; steps 0..T per member): one matrix per
/// member in file order, with the member's index. Throws ParseError naming the file and line on a
/// malformed file, InvalidArgument when it cannot be opened.
struct MemberPath {
  std::size_t member = 0;  ///< the member column
  SampleMatrix positions;  ///< (T + 1) x 2R, as poi_payouts() takes it
};
/// Reads trajectories.csv of a team of `rovers` rovers (see MemberPath).
std::vector<MemberPath> read_trajectories(const std::string& path, std::size_t rovers);

/// One trial's final front against the far POIs of its scenario.
struct TrialEscape {
  std::size_t members = 0;                              ///< paths in trajectories.csv
  std::size_t escaped_members = 0;                      ///< paid by at least one far POI
  bool escaped() const { return escaped_members > 0; }  ///< some member was paid by a far POI
};
/// Reads DIRECTORY/trajectories.csv.
TrialEscape trial_escape(const std::string& trial_directory, const rover::RoverScenario& scenario);

/// far-pois.csv of a run: for every member the run keeps at the end (NSGA-II's final
/// population, SPEA2's archive, MOME's whole archive), `member,in_front,far_paid` (0/1 each;
/// member: the index in the run's final population). An archive that keeps a far-POI member
/// outside the global front shows here, not in trajectories.csv.
std::string kept_far_pois_csv(const rover::RoverScenario& scenario,
                              const std::vector<SampleMatrix>& kept_positions,
                              const std::vector<bool>& in_front);

/// Everything a trial kept against the far POIs: DIRECTORY/far-pois.csv (members: rows;
/// escaped_members: rows with far_paid = 1). Throws InvalidArgument naming the file when it is
/// absent (a trial run before moshape wrote it) and ParseError naming the line when malformed.
TrialEscape kept_escape(const std::string& trial_directory);

}  // namespace moshape
