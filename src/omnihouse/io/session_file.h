// SPDX-License-Identifier: MIT
#pragma once

// The recorded survey session, `omnihouse.session/2` (docs/formats.md; DESIGN.md, "session/"): a
// folder holding everything the robot saw and did, written while it drives so that a crash loses
// at most the cycle in flight and a survey can be resumed or replayed offline.
//
//   <dir>/session.json                     the header: format, file names, the CLI's simulation state
//   <dir>/rig.json (+ rig.*.table.json)    the rig calibration the survey used (WriteRigFile)
//   <dir>/cycles.jsonl                     one navigation::CycleRecord per line, appended and flushed
//   <dir>/images/cycle-0000.lower.png      each cycle's image pair, 8-bit PNG
//   <dir>/images/cycle-0000.upper.png

#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "omnihouse/geometry/result.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/robot/omni_camera_pair.h"

namespace omnihouse::io {

// The format tag of session.json.
inline constexpr std::string_view kSessionFormat = "omnihouse.session/2";

// A session as ReadSession finds it.
struct Session {
  std::string dir;                              // the session folder, as given to ReadSession
  RigFile rig;                                  // the rig calibration the survey used
  // session.json's "simulation" object as compact JSON text (keys in file order); unset when the
  // session has none. Opaque here: only the CLI that stored it reads it.
  std::optional<std::string> simulation_json;
  // The edge detector the survey's perception used (session.json names it as --detector does);
  // unset in sessions recorded before it was stored (they used Otsu's).
  std::optional<navigation::EdgeDetector> detector;
  std::vector<navigation::CycleRecord> cycles;  // the complete cycles, cycle k at index k
  // cycles.jsonl ended in a line without its newline: the cycle in flight when an interrupted
  // survey stopped. It is ignored (not an error); Resume continues after the complete cycles.
  bool dropped_partial_line = false;
};

// Reads a session folder: session.json, the rig file it names (ReadRigFile, tables included) and
// every complete line of the cycles file. Never throws. Errors name the file, the line and cycle,
// and the field as a JSON path, e.g.
//   "out/s/cycles.jsonl: line 7 (cycle 6): points[3]: expected a point [u, v, ...], an array of 9 finite numbers, got ..."
// for: a missing or unreadable file, invalid JSON, a wrong format tag, a missing field, a wrong
// type, an unknown key, a non-finite number, cycle numbers other than 0, 1, 2, ... in file order,
// an empty line, an index into points out of range, a negative forward move or failure count, an
// unknown stop reason. Images are not opened (see LoadCycleImages).
Result<Session> ReadSession(const std::string& dir);

// Loads the image pair a cycle record names, relative to `session_dir`, with the record's
// timestamp. Errors name the file and the cycle: a missing file, a file OpenCV cannot decode (a
// truncated or corrupt PNG), an image that is not 8-bit grey or BGR, a pair of different sizes,
// or a record that names no images (a cycle whose capture failed). Never throws.
Result<robot::ImagePair> LoadCycleImages(const std::string& session_dir, const navigation::CycleRecord& record);

// What SessionWriter::Create does with a folder that already holds session files (any of
// session.json, cycles.jsonl, rig.json, images/: a folder with someone's rig.json is not
// clobbered by accident).
enum class ExistingSession {
  kRefuse,     // fail, touching nothing
  kOverwrite,  // replace them: the header, the rig, an empty cycles file, no images
};

// Writes a session while the survey runs. Each Append leaves complete files on disk (images
// first, then the cycle's line, flushed), so an interruption loses at most the cycle in flight.
// Movable, not copyable; the cycles file stays open for appending while the writer lives.
class SessionWriter {
 public:
  // Starts a session in `dir` (created if needed) with the rig calibration `rig` and, optionally,
  // the CLI's simulation state `simulation_json`, which must be the text of a JSON object (it is
  // stored as given and never read by the survey), and the edge detector the survey uses, if given.
  // Errors: a folder holding a session with
  // kRefuse, a rig WriteRigFile refuses, simulation text that is not a JSON object, a file that
  // cannot be written. session.json is written last, so its presence means a complete header.
  static Result<SessionWriter> Create(const std::string& dir, const RigFile& rig,
                                      const std::optional<std::string>& simulation_json = std::nullopt,
                                      ExistingSession existing = ExistingSession::kRefuse,
                                      std::optional<navigation::EdgeDetector> detector = std::nullopt);
  // Reopens the session in `dir` (ReadSession must accept it), cuts the cycles file to its first
  // keep_cycles lines (in [0, the number of complete cycles]; a dropped partial line goes too) and
  // appends after them: the next Append is cycle keep_cycles. Images of later cycles are left to
  // be overwritten.
  static Result<SessionWriter> Resume(const std::string& dir, int keep_cycles);

  // Writes cycle `record` with its image pair: both PNGs (8-bit grey or BGR, of one size), then
  // the line, then flushes. Sets the record's lower_image / upper_image to
  // "images/cycle-NNNN.lower.png" / ".upper.png" (NNNN the cycle, at least 4 digits). A pair with
  // both images empty (the capture failed, e.g. the last cycle of a kCaptureFailed survey) writes
  // no files and leaves the names empty. Refuses, writing nothing, a record whose cycle is not
  // cycles() or that ReadSession would refuse (non-finite numbers, indices out of range, ...).
  // After a failed write of the line the writer refuses further
  // appends (the file may end in a partial line, which ReadSession drops). Returns true or the error.
  Result<bool> Append(navigation::CycleRecord record, const robot::ImagePair& images);

  // The number of cycles in the cycles file: the next record's cycle number.
  int cycles() const { return cycles_; }
  const std::string& dir() const { return dir_; }

 private:
  SessionWriter(std::string dir, std::string cycles_path, int cycles);
  // Opens the cycles file for appending; an error message or "".
  std::string Open();

  std::string dir_;
  std::string cycles_path_;
  std::ofstream out_;
  int cycles_ = 0;
  bool broken_ = false;  // a line write failed: the file's end is unknown
};

}  // namespace omnihouse::io
