#pragma once
/// \file
/// What a shaping rule remembers between calls, for checkpoints. A rule whose output depends on
/// the calls before (the novelty bonus's archive) implements ShaperState, saving and restoring
/// exactly what it remembers; a rule whose output depends on the call alone (none, the entropy
/// rules: their caches never change an output) derives from StatelessShaper. A run refuses to
/// checkpoint a rule that does neither (a plug-in written before checkpoints), naming it, since
/// resuming it could silently change the results. Implementing ShaperState does not change a
/// rule's binary interface (it is a second base class, found by dynamic_cast), so plug-ins built
/// without it still load.

#include <moshape/core/binary_io.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape {

/// Save and restore of a rule's memory (see the top of this file).
class ShaperState {
 public:
  virtual ~ShaperState() = default;
  /// Writes everything later outputs depend on.
  virtual void save_state(BinaryWriter& out) const = 0;
  /// Reads what save_state() wrote into a rule of the same spec; throws InvalidArgument (the
  /// reader's) on data it cannot use.
  virtual void restore_state(BinaryReader& in) = 0;
};

/// A rule with nothing to remember: saves and restores nothing.
class StatelessShaper : public ShaperState {
 public:
  void save_state(BinaryWriter&) const override {}  ///< nothing to save
  void restore_state(BinaryReader&) override {}     ///< nothing to restore
};

/// The rule's ShaperState, or nullptr when it has none.
inline const ShaperState* shaper_state(const Shaper& shaper) {
  return dynamic_cast<const ShaperState*>(&shaper);
}
/// See the const overload.
inline ShaperState* shaper_state(Shaper& shaper) {
  return dynamic_cast<ShaperState*>(&shaper);
}

}  // namespace moshape
