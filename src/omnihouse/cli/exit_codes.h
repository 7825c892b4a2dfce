// SPDX-License-Identifier: MIT
#pragma once

namespace omnihouse::cli {

// The command's exit codes (README, "Exit codes").
enum ExitCode : int {
  kExitOk = 0,          // the job succeeded
  kExitJobFailed = 1,   // the job ran and failed (e.g. a calibration that did not converge)
  kExitBadInput = 2,    // bad usage, or an input file that is missing or malformed
  kExitUnreliable = 3,  // the job wrote its result, but the result failed its self-checks (layout.json
                        // "status": "unreliable", its "problems" say why): do not trust it unchecked
};

}  // namespace omnihouse::cli
