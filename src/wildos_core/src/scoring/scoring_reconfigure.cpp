#include "wildos_core/scoring/scoring_reconfigure.h"

namespace wildos {

ScoringTuning scoringTuning(const ScoringParams& s, const FrontierScoreMemoryParams& m) {
  ScoringTuning t;
  t.tau_trav = s.tau_trav;
  t.tau_front = s.tau_front;
  t.d_score_max = s.d_score_max;
  t.s_def = m.s_def;
  return t;
}

TunedScoringParams tunedScoringParams(const ScoringParams& scoring, const FrontierScoreMemoryParams& memory,
                                      const ScoringTuning& t) {
  TunedScoringParams out{scoring, memory};
  out.scoring.tau_trav = static_cast<float>(t.tau_trav);
  out.scoring.tau_front = static_cast<float>(t.tau_front);
  out.scoring.d_score_max = t.d_score_max;
  out.memory.s_def = static_cast<float>(t.s_def);
  validateScoringParams(out.scoring);      // throws std::invalid_argument
  FrontierScoreMemory check(out.memory);  // likewise
  return out;
}

ReconfigureChanges changes(const ScoringTuning& a, const ScoringTuning& b) {
  ReconfigureChanges c;
  // As floats, as the scorer holds them: 0.9 from a double and from a float are no change.
  c.add("tau_trav", double(float(a.tau_trav)), double(float(b.tau_trav)));
  c.add("tau_front", double(float(a.tau_front)), double(float(b.tau_front)));
  c.add("d_score_max", a.d_score_max, b.d_score_max);
  c.add("s_def", double(float(a.s_def)), double(float(b.s_def)));
  return c;
}

}  // namespace wildos
