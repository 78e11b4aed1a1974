// The diagnosis' kinds, as enums (their names are the JSON's and the command line's): where model
// and flight meet, and what a diagnosis concludes.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

namespace pds::analysis {

// Where the model meets the flight. kTrajectory (output error): the model is simulated from the
// flight's initial state and compared channel by channel. kEquationError: the model is evaluated
// along the measured flight and compared in C_L and C_D (equation_error.hpp); no trim to flip, so
// it holds where flights sit near a trim boundary, but it sees only what changes the forces.
// kSegmented: output error in windows restarted from the record's state (segmented_track.hpp), so a
// flight that the model would fly into the other trim is still judged where it really flies.
enum class DiagnosisDomain { kTrajectory, kEquationError, kSegmented };
const char* domainName(DiagnosisDomain d);
std::optional<DiagnosisDomain> domainByName(const std::string& name);
std::ostream& operator<<(std::ostream& os, DiagnosisDomain d);

// What a diagnosis concludes: the leader is significant (kEffectFound); the base model's cost is at
// the records' noise (kNoMissingEffect); neither (kUnexplained, with the residual's signature).
enum class Verdict { kEffectFound, kNoMissingEffect, kUnexplained };
const char* verdictName(Verdict v);  // effect_found | no_missing_effect | unexplained (the JSON's)
std::ostream& operator<<(std::ostream& os, Verdict v);

}  // namespace pds::analysis
