// SPDX-License-Identifier: MIT
#include "record/session_file.h"

#include <opencv2/imgcodecs.hpp>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include "core/clock.h"
#include "core/error.h"
#include "core/number_text.h"
#include "record/frame_codec.h"
#include "vision/frame_validator.h"

namespace hx::record {

namespace {

constexpr const char* kDeletedContacts =
    "SELECT contact FROM edit AS e WHERE kind = 'delete' AND id = (SELECT max(id) FROM edit WHERE contact = "
    "e.contact)";

constexpr const char* kFormat = "haptic-explorer-session 1";

constexpr const char* kSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE calibration_sample(pose TEXT NOT NULL, n INTEGER NOT NULL, raw BLOB NOT NULL);
-- The samples of each touch of a calibration by touch, with the touch's finger and target
-- (p_world then n_world, 6 doubles) repeated on each.
CREATE TABLE calibration_touch(touch INTEGER NOT NULL, finger INTEGER NOT NULL, target_kind INTEGER NOT NULL,
                               dot INTEGER NOT NULL, target BLOB NOT NULL, t_ns INTEGER NOT NULL,
                               raw BLOB NOT NULL, band BLOB NOT NULL);
-- The same for the touches that closed the session, after exploring (Exploration::close()).
-- Older files have no such table.
CREATE TABLE closing_touch(touch INTEGER NOT NULL, finger INTEGER NOT NULL, target_kind INTEGER NOT NULL,
                           dot INTEGER NOT NULL, target BLOB NOT NULL, t_ns INTEGER NOT NULL,
                           raw BLOB NOT NULL, band BLOB NOT NULL);
-- Glove samples (kind 0), stereo frames (kind 1; their images as PNG, or as HXZ1 in roi
-- sessions, src/record/frame_codec.h) and a robot arm's wrist poses (kind 2) in
-- the order the session saw them.
CREATE TABLE event(seq INTEGER PRIMARY KEY, kind INTEGER NOT NULL, t_ns INTEGER NOT NULL,
                   glove_raw BLOB, glove_contact BLOB,
                   frame_index INTEGER, left_png BLOB, right_png BLOB, truth BLOB, visible INTEGER,
                   pixels_hash INTEGER);
-- The frames kept as their band region (roi frames), by their event's seq: the whole
-- images' size, each image's kept rectangle (its pixels are the event's PNG; the rest is
-- black), and the whole images' levels (mean, saturated pixels) for the frame check. Older
-- files have no such table.
CREATE TABLE frame_kept(seq INTEGER PRIMARY KEY, width INTEGER NOT NULL, height INTEGER NOT NULL,
                        left_x INTEGER NOT NULL, left_y INTEGER NOT NULL, left_w INTEGER NOT NULL,
                        left_h INTEGER NOT NULL, right_x INTEGER NOT NULL, right_y INTEGER NOT NULL,
                        right_w INTEGER NOT NULL, right_h INTEGER NOT NULL, left_mean REAL NOT NULL,
                        left_saturated INTEGER NOT NULL, right_mean REAL NOT NULL,
                        right_saturated INTEGER NOT NULL);
-- Each change of the band's colours to the light, after the frame of its index: 'learned'
-- from scratch or 'adapted', as a colours file's text (hx band learn-colours). Older files
-- have no such table.
CREATE TABLE band_colours(n INTEGER PRIMARY KEY, t_ns INTEGER NOT NULL, frame_index INTEGER NOT NULL,
                          kind TEXT NOT NULL, yaml TEXT NOT NULL);
-- The wrist pose of each kind-2 event, by its seq: T_world_wrist as 16 doubles, column-major.
CREATE TABLE wrist_pose(seq INTEGER PRIMARY KEY, pose BLOB NOT NULL);
CREATE TABLE contact(n INTEGER PRIMARY KEY, t_ns INTEGER NOT NULL, finger INTEGER NOT NULL,
                     x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL, quality REAL NOT NULL,
                     wrist BLOB NOT NULL, theta BLOB NOT NULL);
-- The covariance of each contact to which every source of error gave its share (m^2, world
-- frame, 9 doubles column-major), by the contact's n. Older files have no such table.
CREATE TABLE contact_covariance(n INTEGER PRIMARY KEY, covariance BLOB NOT NULL);
-- Edits never rewrite a contact: a deletion is a row naming it, and undoing it another
-- ('restore'); a contact's latest edit says whether it is deleted.
CREATE TABLE edit(id INTEGER PRIMARY KEY, kind TEXT NOT NULL, contact INTEGER NOT NULL, made_utc TEXT NOT NULL);
)sql";

[[noreturn]] void throwFor(const std::filesystem::path& file, sqlite3* db, const std::string& doing) {
  std::string message = doing;
  if (db != nullptr) message += ": " + std::string(sqlite3_errmsg(db));
  const int code = db != nullptr ? sqlite3_extended_errcode(db) : SQLITE_ERROR;
  if ((code & 0xff) == SQLITE_FULL) message += " (the disk is full; free space and record a new session)";
  if ((code & 0xff) == SQLITE_NOTADB || (code & 0xff) == SQLITE_CORRUPT)
    message += " (expected a Haptic Explorer session file)";
  throw FileError({file, std::nullopt, std::nullopt}, message);
}

// One prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::filesystem::path& file, const char* sql) : db_(db), file_(file) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK)
      throwFor(file, db, "reading the session");
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value) {
    check(sqlite3_bind_int64(statement_, index, value));
    return *this;
  }
  Statement& bind(int index, double value) {
    check(sqlite3_bind_double(statement_, index, value));
    return *this;
  }
  Statement& bind(int index, const std::string& text) {
    check(sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bindBlob(int index, const void* data, std::size_t bytes) {
    check(sqlite3_bind_blob64(statement_, index, data, bytes, SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bindNull(int index) {
    check(sqlite3_bind_null(statement_, index));
    return *this;
  }
  /// True while there is a row.
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throwFor(file_, db_, "reading the session");
  }
  void run() {
    while (step()) {
    }
    reset();
  }
  /// Ready to run again with new bindings.
  void reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }
  double real(int column) const { return sqlite3_column_double(statement_, column); }
  bool isNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }
  std::string text(int column) const {
    const unsigned char* value = sqlite3_column_text(statement_, column);
    return value ? std::string(reinterpret_cast<const char*>(value),
                               static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)))
                 : std::string();
  }
  std::vector<unsigned char> blob(int column) const {
    const auto* data = static_cast<const unsigned char*>(sqlite3_column_blob(statement_, column));
    return data ? std::vector<unsigned char>(data, data + sqlite3_column_bytes(statement_, column))
                : std::vector<unsigned char>();
  }

 private:
  void check(int rc) {
    if (rc != SQLITE_OK) throwFor(file_, db_, "writing the session");
  }
  sqlite3* db_;
  const std::filesystem::path& file_;
  sqlite3_stmt* statement_ = nullptr;
};

void execute(sqlite3* db, const std::filesystem::path& file, const char* sql, const char* doing) {
  char* error = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    sqlite3_free(error);
    throwFor(file, db, doing);
  }
}

template <typename Vector>
std::vector<unsigned char> bytesOf(const Vector& values) {
  std::vector<unsigned char> bytes(sizeof(double) * static_cast<std::size_t>(values.size()));
  if (!bytes.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

Eigen::VectorXd doublesOf(const std::vector<unsigned char>& bytes, const std::filesystem::path& file,
                          const std::string& what) {
  if (bytes.size() % sizeof(double) != 0) {
    throw FileError(
        {file, std::nullopt, std::nullopt},
        what + ": expected a whole number of 8-byte values, got " + std::to_string(bytes.size()) + " bytes");
  }
  Eigen::VectorXd values(static_cast<Eigen::Index>(bytes.size() / sizeof(double)));
  if (!bytes.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

// The database at `file`, opened with `flags`; `doing` names what failed.
Database openDatabase(const std::filesystem::path& file, int flags, const char* doing) {
  sqlite3* handle = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &handle, flags, nullptr);
  Database db(handle);  // closed on every way out, even when opening failed
  if (rc != SQLITE_OK) {
    const std::string message = handle ? sqlite3_errmsg(handle) : "out of memory";
    throw FileError({file, std::nullopt, std::nullopt}, std::string(doing) + ": " + message);
  }
  return db;
}

Database openExisting(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw FileError({file, std::nullopt, std::nullopt}, "no such session file");
  }
  // Read-write: opening is what recovers a file a crash left behind.
  Database db = openDatabase(file, SQLITE_OPEN_READWRITE, "cannot open the session");
  sqlite3_busy_timeout(db.get(), 2000);
  const std::string expected = std::string("expected a session file of format '") + kFormat + "'";
  std::string got;
  try {
    Statement format(db.get(), file, "SELECT value FROM meta WHERE key = 'format'");
    if (!format.step())
      got = "it has no format";
    else if (format.text(0) != kFormat)
      got = "got '" + format.text(0) + "'";
  } catch (const FileError& failure) {
    got = failure.reason();
  }
  if (!got.empty()) throw FileError({file, std::nullopt, std::nullopt}, expected + "; " + got);
  return db;
}

std::string metaValue(sqlite3* db, const std::filesystem::path& file, const char* key) {
  Statement statement(db, file, "SELECT value FROM meta WHERE key = ?1");
  statement.bind(1, std::string(key));
  if (!statement.step())
    throw FileError({file, std::nullopt, std::nullopt}, std::string("the session has no '") + key + "'");
  return statement.text(0);
}

// A number of the meta table, read the same in every locale.
double metaNumber(sqlite3* db, const std::filesystem::path& file, const char* key) {
  const std::string text = metaValue(db, file, key);
  const std::optional<double> value = parseNumber(text);
  if (!value) {
    throw FileError({file, std::nullopt, std::nullopt},
                    std::string("the session's '") + key + "' is not a number: '" + text + "'");
  }
  return *value;
}

// A pose as the meta table holds it: its 4 x 4 matrix row by row, each number exact.
std::string textOfTransform(const Transform3& T) {
  std::string text;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) text += (text.empty() ? "" : " ") + exactText(T.matrix()(r, c));
  return text;
}

Transform3 transformOfText(const std::string& text, const std::filesystem::path& file, const char* key) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find(' ', begin), text.size());
    const std::optional<double> value = parseNumber(text.substr(begin, end - begin));
    if (!value) break;
    values.push_back(*value);
    begin = end + 1;
  }
  Transform3 T = Transform3::Identity();
  if (values.size() == 16)
    T.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(values.data());
  if (values.size() != 16 || !isRotation(T.linear(), 1e-9) ||
      T.matrix().row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw FileError({file, std::nullopt, std::nullopt},
                    std::string("the session's '") + key +
                        "' is not a pose: expected 16 numbers, a 4 x 4 matrix row by row with a rotation, "
                        "got '" +
                        text + "'");
  }
  return T;
}

SessionInfo infoOf(sqlite3* db, const std::filesystem::path& file) {
  SessionInfo info;
  info.config.scenario_name = metaValue(db, file, "scenario_name");
  info.config.scenario_yaml = metaValue(db, file, "scenario_yaml");
  info.config.tool_version = metaValue(db, file, "tool_version");
  try {
    info.config.method = methodFromName(metaValue(db, file, "method"));
    info.config.frames = frameStorageFromName(metaValue(db, file, "frames"));
  } catch (const std::invalid_argument& e) {
    throw FileError({file, std::nullopt, std::nullopt},
                    std::string("the session's configuration: ") + e.what());
  }
  try {
    info.config.seed = std::stoull(metaValue(db, file, "seed"));
  } catch (const std::logic_error&) {
    throw FileError({file, std::nullopt, std::nullopt}, "the session's seed is not a number");
  }
  info.config.duration_s = metaNumber(db, file, "duration_s");
  info.complete = metaValue(db, file, "complete") == "1";
  Statement learning(db, file, "SELECT value FROM meta WHERE key = 'band_colours'");
  info.config.learns_band_colours = learning.step() && learning.text(0) == "learned";
  Statement centres(db, file, "SELECT value FROM meta WHERE key = 'blob_centres'");
  info.config.soft_blob_centres = centres.step() && centres.text(0) == "soft";
  // Sessions before live recording have no source: simulated.
  Statement source(db, file, "SELECT value FROM meta WHERE key = 'source'");
  const std::string source_name = source.step() ? source.text(0) : "simulation";
  if (source_name == "live") {
    info.config.source = SessionSource::kLive;
    SessionConfig::Live& live = info.config.live;
    live.glove = metaValue(db, file, "live.glove");
    live.glove_profile = metaValue(db, file, "live.glove_profile");
    live.cameras = metaValue(db, file, "live.cameras");
    live.band = metaValue(db, file, "live.band");
    live.glove_calibration_yaml = metaValue(db, file, "live.glove_calibration_yaml");
    live.stereo_calibration_yaml = metaValue(db, file, "live.stereo_calibration_yaml");
    // Sessions before calibration by touch have no hand calibration.
    Statement hand(db, file, "SELECT value FROM meta WHERE key = 'live.hand_calibration_yaml'");
    if (hand.step()) live.hand_calibration_yaml = hand.text(0);
    Statement colours(db, file, "SELECT value FROM meta WHERE key = 'live.band_colours_yaml'");
    if (colours.step()) live.band_colours_yaml = colours.text(0);
    // Sessions before live robot recording have no robot.
    Statement urdf(db, file, "SELECT value FROM meta WHERE key = 'live.urdf'");
    if (urdf.step()) {
      live.urdf = urdf.text(0);
      live.urdf_text = metaValue(db, file, "live.urdf_text");
      live.tips = metaValue(db, file, "live.tips");
      live.wrist = metaValue(db, file, "live.wrist");
      const std::string threshold = metaValue(db, file, "live.contact_threshold");
      if (!threshold.empty()) live.contact_threshold = metaNumber(db, file, "live.contact_threshold");
    }
    // Sessions before a world on the sheet, and those without one, have none.
    Statement world(db, file, "SELECT value FROM meta WHERE key = 'live.T_world_left'");
    if (world.step()) {
      live.sheet = metaValue(db, file, "live.sheet");
      live.T_world_left = transformOfText(world.text(0), file, "live.T_world_left");
    }
    live.frame_rate_hz = metaNumber(db, file, "live.frame_rate_hz");
    live.hand_length_m = metaNumber(db, file, "live.hand_length_m");
    live.hand_breadth_m = metaNumber(db, file, "live.hand_breadth_m");
  } else if (source_name != "simulation") {
    throw FileError({file, std::nullopt, std::nullopt},
                    "the session's source is '" + source_name + "', expected 'simulation' or 'live'");
  }
  Statement counts(
      db, file,
      (std::string("SELECT (SELECT count(*) FROM contact), (SELECT count(*) FROM (") + kDeletedContacts +
       ")),"
       " (SELECT count(*) FROM event WHERE kind = 1), (SELECT count(*) FROM event WHERE kind = 0),"
       " (SELECT max(t_ns) FROM event WHERE kind IN (1, 2)), (SELECT count(*) FROM event WHERE kind = 2)")
          .c_str());
  counts.step();
  info.deleted = counts.integer(1);
  info.contacts = counts.integer(0) - info.deleted;
  info.frames = counts.integer(2);
  info.glove_samples = counts.integer(3);
  info.duration_s = counts.isNull(4) ? 0.0 : static_cast<double>(counts.integer(4)) * 1e-9;
  info.wrist_poses = counts.integer(5);
  Statement has_colours(db, file,
                        "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'band_colours'");
  if (has_colours.step()) {
    Statement colours(
        db, file,
        "SELECT (SELECT count(*) FROM band_colours WHERE kind = 'learned'), (SELECT count(*) FROM "
        "band_colours WHERE kind = 'adapted')");
    colours.step();
    info.colours_learned = colours.integer(0);
    info.colours_adapted = colours.integer(1);
  }
  std::error_code error;
  for (const char* suffix : {"", "-wal"}) {
    const auto bytes = std::filesystem::file_size(file.string() + suffix, error);
    if (!error) info.file_bytes += static_cast<std::int64_t>(bytes);
  }
  return info;
}

Database openForWriting(const std::filesystem::path& file) {
  return openDatabase(file, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, "cannot create the session");
}

// A new name is durable only once its directory is synced.
void syncDirectoryOf(const std::filesystem::path& file) {
  const std::filesystem::path directory =
      file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// One edit row per contact, in the caller's transaction.
void insertEdits(sqlite3* db, const std::filesystem::path& file, const std::vector<long long>& numbers,
                 ContactEdit edit) {
  Statement exists(db, file, "SELECT count(*) FROM contact WHERE n = ?1");
  Statement insert(db, file, "INSERT INTO edit(kind, contact, made_utc) VALUES (?1, ?2, ?3)");
  const std::string made_utc = utcNow();
  for (long long number : numbers) {
    exists.bind(1, static_cast<std::int64_t>(number));
    exists.step();
    const bool known = exists.integer(0) > 0;
    exists.reset();
    if (!known)
      throwInvalidArgument("hx::record::editContacts()",
                           "the session has no contact " + std::to_string(number));
    insert.bind(1, std::string(edit == ContactEdit::kDelete ? "delete" : "restore"))
        .bind(2, static_cast<std::int64_t>(number))
        .bind(3, made_utc)
        .run();
  }
}

}  // namespace

void DatabaseCloser::operator()(sqlite3* db) const { sqlite3_close(db); }

const char* frameStorageName(FrameStorage frames) {
  switch (frames) {
    case FrameStorage::kFull:
      return "full";
    case FrameStorage::kRendered:
      return "rendered";
    case FrameStorage::kRoi:
      return "roi";
  }
  return "full";
}

FrameStorage frameStorageFromName(const std::string& name) {
  if (name == "full" || name == "png") return FrameStorage::kFull;
  if (name == "rendered") return FrameStorage::kRendered;
  if (name == "roi") return FrameStorage::kRoi;
  throwInvalidArgument("hx::record::frameStorageFromName()",
                       expectedGot("frames 'full' (or 'png'), 'roi' or 'rendered'", "'" + name + "'"));
}

const char* sessionSourceName(SessionSource source) {
  return source == SessionSource::kLive ? "live" : "simulation";
}

std::uint64_t pixelsHash(const vision::StereoFrame& frame) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const cv::Mat* image : {&frame.left, &frame.right}) {
    for (int y = 0; y < image->rows; ++y) {
      const unsigned char* row = image->ptr<unsigned char>(y);
      for (std::size_t x = 0; x < image->cols * image->elemSize(); ++x)
        hash = (hash ^ row[x]) * 1099511628211ULL;
    }
  }
  return hash;
}

SessionWriter::SessionWriter(const std::filesystem::path& file, const SessionConfig& config,
                             ContactCallback on_durable)
    : file_(file), on_durable_(std::move(on_durable)), frames_(config.frames) {
  if (config.source == SessionSource::kLive && config.frames == FrameStorage::kRendered) {
    throwInvalidArgument("hx::record::SessionWriter",
                         "a live session keeps its frames as full or roi: nothing can render them again");
  }
  if (std::filesystem::exists(file)) {
    throw FileError({file, std::nullopt, std::nullopt},
                    "exists already; a session is never overwritten: choose a new name");
  }
  // The file is set up under a temporary name and appears under its own only when its
  // configuration is in: a crash during set-up never leaves a file of that name without a whole
  // configuration.
  const std::filesystem::path part = file.string() + ".part";
  std::error_code ignored;
  for (const char* suffix : {"", "-journal"}) std::filesystem::remove(part.string() + suffix, ignored);
  db_ = openForWriting(part);
  try {
    execute(db_.get(), part, "PRAGMA synchronous = FULL;", "setting up the session");
    execute(db_.get(), part, "BEGIN", "creating the session");
    execute(db_.get(), part, kSchema, "creating the session");
    Statement meta(db_.get(), part, "INSERT INTO meta(key, value) VALUES (?1, ?2)");
    const std::pair<const char*, std::string> values[] = {
        {"format", kFormat},
        {"tool_version", config.tool_version},
        {"scenario_name", config.scenario_name},
        {"scenario_yaml", config.scenario_yaml},
        {"method", methodName(config.method)},
        {"seed", std::to_string(config.seed)},
        {"duration_s", exactText(config.duration_s)},
        {"created_utc", utcNow()},
        {"frames", frameStorageName(config.frames)},
        {"band_colours", config.learns_band_colours ? "learned" : "fixed"},
        {"blob_centres", config.soft_blob_centres ? "soft" : "labelled"},
        {"complete", "0"}};
    for (const auto& [key, value] : values) meta.bind(1, std::string(key)).bind(2, value).run();
    if (config.source == SessionSource::kLive) {
      const SessionConfig::Live& live = config.live;
      const auto exact = [](double value) { return exactText(value); };  // every bit back on reading
      const std::pair<const char*, std::string> live_values[] = {
          {"source", sessionSourceName(SessionSource::kLive)},
          {"live.glove", live.glove},
          {"live.glove_profile", live.glove_profile},
          {"live.cameras", live.cameras},
          {"live.band", live.band},
          {"live.frame_rate_hz", exact(live.frame_rate_hz)},
          {"live.hand_length_m", exact(live.hand_length_m)},
          {"live.hand_breadth_m", exact(live.hand_breadth_m)},
          {"live.glove_calibration_yaml", live.glove_calibration_yaml},
          {"live.stereo_calibration_yaml", live.stereo_calibration_yaml},
          {"live.hand_calibration_yaml", live.hand_calibration_yaml},
          {"live.band_colours_yaml", live.band_colours_yaml}};
      for (const auto& [key, value] : live_values) meta.bind(1, std::string(key)).bind(2, value).run();
      if (!live.urdf.empty()) {
        const std::pair<const char*, std::string> robot_values[] = {
            {"live.urdf", live.urdf},
            {"live.urdf_text", live.urdf_text},
            {"live.tips", live.tips},
            {"live.wrist", live.wrist},
            {"live.contact_threshold", live.contact_threshold ? exact(*live.contact_threshold) : ""}};
        for (const auto& [key, value] : robot_values) meta.bind(1, std::string(key)).bind(2, value).run();
      }
    }
    execute(db_.get(), part, "COMMIT", "creating the session");
  } catch (...) {
    db_.reset();
    std::filesystem::remove(part, ignored);
    throw;
  }
  db_.reset();
  // link() and unlink() rather than rename(): a file that appeared meanwhile is never replaced.
  if (::link(part.c_str(), file.c_str()) != 0) {
    const int error = errno;
    std::filesystem::remove(part, ignored);
    throw FileError({file, std::nullopt, std::nullopt},
                    error == EEXIST ? "exists already; a session is never overwritten: choose a new name"
                                    : "cannot create the session: " + std::string(std::strerror(error)));
  }
  std::filesystem::remove(part, ignored);
  syncDirectoryOf(file);
  db_ = openForWriting(file);
  try {
    // WAL with full syncs: a commit is on disk when it returns, and a crash cannot tear it.
    execute(db_.get(), file_, "PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL;",
            "setting up the session");
    execute(db_.get(), file_, "BEGIN", "writing the session");
  } catch (...) {
    db_.reset();
    throw;
  }
}

void SessionWriter::editContacts(const std::vector<long long>& numbers, ContactEdit edit) {
  if (failed_)
    throw FileError({file_, std::nullopt, std::nullopt},
                    "the recording stopped after an error: it takes no edits");
  try {
    insertEdits(db_.get(), file_, numbers, edit);
    execute(db_.get(), file_, "COMMIT; BEGIN", "committing the edit");
  } catch (const FileError&) {
    fail("committing an edit");
  }
}

SessionWriter::~SessionWriter() {
  // What is pending is committed (still incomplete unless finish() ran); errors are moot now.
  if (db_ && !failed_) sqlite3_exec(db_.get(), "COMMIT", nullptr, nullptr, nullptr);
}

void SessionWriter::fail(const std::string& what) {
  failed_ = true;
  std::string message = std::string(sqlite3_errmsg(db_.get()));
  sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
  throwFor(
      file_, db_.get(),
      what + "; acquisition stopped, the " + std::to_string(contacts_) + " contacts acknowledged are intact");
}

void SessionWriter::calibrationPoses(const std::vector<glove::PoseRecording>& poses) {
  try {
    Statement insert(db_.get(), file_, "INSERT INTO calibration_sample(pose, n, raw) VALUES (?1, ?2, ?3)");
    for (const glove::PoseRecording& pose : poses) {
      for (std::size_t n = 0; n < pose.raw.size(); ++n) {
        const auto bytes = bytesOf(pose.raw[n]);
        insert.bind(1, pose.pose)
            .bind(2, static_cast<std::int64_t>(n))
            .bindBlob(3, bytes.data(), bytes.size())
            .run();
      }
    }
  } catch (const FileError&) {
    fail("recording the calibration poses");
  }
}

void SessionWriter::worldOnSheet(const std::string& sheet, const Transform3& T_world_left) {
  if (failed_) return;
  try {
    Statement meta(db_.get(), file_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)");
    meta.bind(1, std::string("live.sheet")).bind(2, sheet).run();
    meta.bind(1, std::string("live.T_world_left")).bind(2, textOfTransform(T_world_left)).run();
  } catch (const FileError&) {
    fail("recording the world found on the sheet");
  }
}

void SessionWriter::calibrationTouches(const std::vector<calibration::Touch>& touches) {
  writeTouches("calibration_touch", touches);
}

void SessionWriter::closingTouches(const std::vector<calibration::Touch>& touches) {
  writeTouches("closing_touch", touches);
}

void SessionWriter::writeTouches(const std::string& table, const std::vector<calibration::Touch>& touches) {
  if (failed_) return;
  try {
    const std::string sql = "INSERT INTO " + table +
                            "(touch, finger, target_kind, dot, target, t_ns, raw, band) "
                            "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)";
    Statement insert(db_.get(), file_, sql.c_str());
    for (std::size_t n = 0; n < touches.size(); ++n) {
      const calibration::Touch& touch = touches[n];
      Eigen::Matrix<double, 6, 1> target;
      target << touch.target.p_world, touch.target.n_world;
      for (const calibration::TouchSample& sample : touch.samples) {
        const auto raw = bytesOf(sample.raw);
        const Eigen::Matrix4d band = sample.T_world_band.matrix();
        insert.bind(1, static_cast<std::int64_t>(n))
            .bind(2, static_cast<std::int64_t>(touch.finger))
            .bind(3, static_cast<std::int64_t>(touch.target.kind))
            .bind(4, static_cast<std::int64_t>(touch.target.dot))
            .bindBlob(5, target.data(), sizeof(double) * 6)
            .bind(6, sample.time.nanoseconds())
            .bindBlob(7, raw.data(), raw.size());
        insert.bindBlob(8, band.data(), sizeof(double) * 16).run();
      }
    }
  } catch (const FileError&) {
    fail(table == "calibration_touch" ? "recording the calibration touches"
                                      : "recording the closing touches");
  }
}

void SessionWriter::gloveSample(const glove::GloveSample& sample) {
  if (failed_) return;
  try {
    Statement insert(
        db_.get(), file_,
        "INSERT INTO event(seq, kind, t_ns, glove_raw, glove_contact) VALUES (?1, 0, ?2, ?3, ?4)");
    const auto raw = bytesOf(sample.raw);
    unsigned char contact[hand::kFingerCount];
    for (int f = 0; f < hand::kFingerCount; ++f)
      contact[f] = sample.contact[f] ? (*sample.contact[f] ? 1 : 0) : 2;
    insert.bind(1, static_cast<std::int64_t>(sequence_++))
        .bind(2, sample.time.nanoseconds())
        .bindBlob(3, raw.data(), raw.size());
    insert.bindBlob(4, contact, sizeof contact).run();
  } catch (const FileError&) {
    fail("recording a glove sample");
  }
}

namespace {

// A roi frame's region grows by this many pixels around what the tracker read, so that a
// replay by another method, or with another calibration, still finds the band's edges.
constexpr int kKeptMarginPx = 16;
// And a whole frame is kept at least this often.
constexpr Duration kWholeFrameEvery = std::chrono::seconds(1);

bool croppable(const vision::StereoFrame& frame) {
  return !frame.left.empty() && frame.left.type() == CV_8UC3 && frame.right.type() == CV_8UC3 &&
         frame.left.size() == frame.right.size();
}

// What to keep of an image the tracker read `read` of; empty when it read nothing.
cv::Rect keptRegion(const cv::Rect& read, const cv::Size& size) {
  if (read.area() == 0) return {};
  const cv::Rect grown(read.x - kKeptMarginPx, read.y - kKeptMarginPx, read.width + 2 * kKeptMarginPx,
                       read.height + 2 * kKeptMarginPx);
  return grown & cv::Rect(cv::Point(0, 0), size);
}

}  // namespace

void SessionWriter::frame(const vision::StereoFrame& frame, const std::optional<vision::FrameRead>& read) {
  if (failed_) return;
  try {
    // A roi frame keeps what was read of it, unless the tracker searched a whole image or a
    // whole frame is due; a frame the check rejected is kept whole.
    std::optional<vision::FrameRead> kept;
    if (frames_ == FrameStorage::kRoi && read && croppable(frame)) {
      const cv::Rect whole(cv::Point(0, 0), frame.left.size());
      const bool whole_read = read->regions.left == whole || read->regions.right == whole;
      const bool whole_due = !last_whole_frame_ || frame.time - *last_whole_frame_ >= kWholeFrameEvery;
      if (!whole_read && !whole_due) {
        kept = *read;
        kept->regions = {keptRegion(read->regions.left, whole.size()),
                         keptRegion(read->regions.right, whole.size())};
      }
    }
    if (frames_ == FrameStorage::kRoi && !kept) last_whole_frame_ = frame.time;
    std::vector<unsigned char> left, right;
    const auto encode = [&](const cv::Mat& image, const cv::Rect* region, std::vector<unsigned char>& bytes) {
      if (region != nullptr && region->area() == 0) return;  // nothing of it read: nothing kept
      if (frames_ == FrameStorage::kRoi && image.type() == CV_8UC3) {
        bytes = encodeFrameImage(region != nullptr ? image(*region) : image);
        return;
      }
      // Lossless, and quick to write: the lowest compression level.
      if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
        throw FileError({file_, std::nullopt, std::nullopt},
                        "cannot encode frame " + std::to_string(frame.index) + " as PNG");
      }
    };
    if (frames_ != FrameStorage::kRendered) {
      encode(frame.left, kept ? &kept->regions.left : nullptr, left);
      encode(frame.right, kept ? &kept->regions.right : nullptr, right);
    }
    Statement insert(
        db_.get(), file_,
        "INSERT INTO event(seq, kind, t_ns, frame_index, left_png, right_png, truth, visible, pixels_hash)"
        " VALUES (?1, 1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    const auto seq = static_cast<std::int64_t>(sequence_++);
    insert.bind(1, seq).bind(2, frame.time.nanoseconds()).bind(3, static_cast<std::int64_t>(frame.index));
    if (frames_ == FrameStorage::kRendered) {
      insert.bindNull(4).bindNull(5).bind(8, static_cast<std::int64_t>(pixelsHash(frame)));
    } else {
      insert.bindBlob(4, left.data(), left.size()).bindBlob(5, right.data(), right.size()).bindNull(8);
    }
    if (frame.T_left_band_true) {
      const Eigen::Matrix4d matrix = frame.T_left_band_true->matrix();
      insert.bindBlob(6, matrix.data(), sizeof(double) * 16);
    } else {
      insert.bindNull(6);
    }
    if (frame.band_visible_true) {
      insert.bind(7, static_cast<std::int64_t>(*frame.band_visible_true));
    } else {
      insert.bindNull(7);
    }
    insert.run();
    if (kept) {
      Statement regions(
          db_.get(), file_,
          "INSERT INTO frame_kept VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, "
          "?14, ?15)");
      regions.bind(1, seq).bind(2, std::int64_t{frame.left.cols}).bind(3, std::int64_t{frame.left.rows});
      int column = 4;
      for (const cv::Rect& region : {kept->regions.left, kept->regions.right}) {
        for (const int value : {region.x, region.y, region.width, region.height})
          regions.bind(column++, std::int64_t{value});
      }
      regions.bind(12, kept->left_levels.mean)
          .bind(13, static_cast<std::int64_t>(kept->left_levels.saturated))
          .bind(14, kept->right_levels.mean)
          .bind(15, static_cast<std::int64_t>(kept->right_levels.saturated))
          .run();
    }
  } catch (const FileError&) {
    fail("recording a frame");
  }
}

void SessionWriter::wristPose(const explore::WristPose& pose) {
  if (failed_) return;
  try {
    const std::int64_t seq = sequence_++;
    Statement event(db_.get(), file_, "INSERT INTO event(seq, kind, t_ns) VALUES (?1, 2, ?2)");
    event.bind(1, seq).bind(2, pose.time.nanoseconds()).run();
    Statement insert(db_.get(), file_, "INSERT INTO wrist_pose(seq, pose) VALUES (?1, ?2)");
    const Eigen::Matrix4d matrix = pose.T_world_wrist.matrix();
    insert.bind(1, seq).bindBlob(2, matrix.data(), sizeof(double) * 16).run();
  } catch (const FileError&) {
    fail("recording a wrist pose");
  }
}

void SessionWriter::bandColours(const vision::ColourChange& change) {
  if (failed_) return;
  try {
    Statement insert(db_.get(), file_,
                     "INSERT INTO band_colours(t_ns, frame_index, kind, yaml) VALUES (?1, ?2, ?3, ?4)");
    insert.bind(1, change.time.nanoseconds())
        .bind(2, change.frame_index)
        .bind(3, std::string(vision::colourChangeName(change.kind)))
        .bind(4, vision::bandColoursText(change.learned,
                                         "frame " + std::to_string(change.frame_index) + " of the session"))
        .run();
  } catch (const FileError&) {
    fail("recording the band's colours");
  }
}

void SessionWriter::contactsAdded(const std::vector<explore::ContactPoint>& contacts, std::size_t first_new) {
  if (failed_) {
    throw FileError({file_, std::nullopt, std::nullopt},
                    "the recording stopped after an error: no contact is acquired any more");
  }
  try {
    Statement insert(db_.get(), file_,
                     "INSERT INTO contact(n, t_ns, finger, x, y, z, quality, wrist, theta) VALUES (?1, ?2, "
                     "?3, ?4, ?5, ?6, ?7, ?8, ?9)");
    for (std::size_t i = first_new; i < contacts.size(); ++i) {
      const explore::ContactPoint& contact = contacts[i];
      const Eigen::Matrix4d wrist = contact.T_world_wrist.matrix();
      const auto theta = bytesOf(contact.theta);
      insert.bind(1, static_cast<std::int64_t>(contacts_ + 1 + static_cast<long long>(i - first_new)))
          .bind(2, contact.time.nanoseconds())
          .bind(3, static_cast<std::int64_t>(contact.finger))
          .bind(4, contact.p_world.x())
          .bind(5, contact.p_world.y())
          .bind(6, contact.p_world.z())
          .bind(7, contact.quality)
          .bindBlob(8, wrist.data(), sizeof(double) * 16)
          .bindBlob(9, theta.data(), theta.size())
          .run();
      if (contact.covariance_complete) {
        Statement covariance(db_.get(), file_,
                             "INSERT INTO contact_covariance(n, covariance) VALUES (?1, ?2)");
        covariance.bind(1, static_cast<std::int64_t>(contacts_ + 1 + static_cast<long long>(i - first_new)))
            .bindBlob(2, contact.covariance.data(), sizeof(double) * 9)
            .run();
      }
    }
    // The commit is the acquisition: only after it do the contacts count.
    execute(db_.get(), file_, "COMMIT", "committing the contacts");
    execute(db_.get(), file_, "BEGIN", "writing the session");
  } catch (const FileError&) {
    fail("committing contacts");
  }
  for (std::size_t i = first_new; i < contacts.size(); ++i) {
    ++contacts_;
    if (on_durable_) on_durable_(contacts_, contacts[i]);
  }
}

void SessionWriter::finish() {
  if (failed_) return;
  try {
    execute(db_.get(), file_, "UPDATE meta SET value = '1' WHERE key = 'complete'; COMMIT",
            "finishing the session");
    // Fold the journal into the file, so that a finished session is one file.
    execute(db_.get(), file_, "PRAGMA wal_checkpoint(TRUNCATE); BEGIN", "finishing the session");
  } catch (const FileError&) {
    fail("finishing the session");
  }
}

SessionInfo readSessionInfo(const std::filesystem::path& file) {
  return infoOf(openExisting(file).get(), file);
}

std::vector<explore::ContactPoint> readContacts(const std::filesystem::path& file) {
  const Database db = openExisting(file);
  std::vector<explore::ContactPoint> contacts;
  bool with_covariances = false;
  {
    Statement table(db.get(), file,
                    "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'contact_covariance'");
    with_covariances = table.step();
  }
  {
    Statement select(
        db.get(), file,
        (std::string("SELECT t_ns, finger, x, y, z, quality, wrist, theta, ") +
         (with_covariances ? "(SELECT covariance FROM contact_covariance AS v WHERE v.n = c.n)" : "NULL") +
         ", n FROM contact AS c WHERE n NOT IN (" + kDeletedContacts + ") ORDER BY n")
            .c_str());
    while (select.step()) {
      explore::ContactPoint contact;
      contact.time = Timestamp(std::chrono::nanoseconds(select.integer(0)));
      const std::int64_t finger = select.integer(1);
      if (finger < 0 || finger >= hand::kFingerCount)
        throw FileError({file, std::nullopt, std::nullopt}, "a contact names no finger");
      contact.finger = static_cast<hand::Finger>(finger);
      contact.p_world = Vector3(select.real(2), select.real(3), select.real(4));
      contact.quality = select.real(5);
      const Eigen::VectorXd wrist = doublesOf(select.blob(6), file, "a contact's wrist pose");
      if (wrist.size() != 16)
        throw FileError({file, std::nullopt, std::nullopt}, "a contact's wrist pose: expected 16 values");
      contact.T_world_wrist.matrix() = Eigen::Map<const Eigen::Matrix4d>(wrist.data());
      contact.theta = doublesOf(select.blob(7), file, "a contact's joint angles");
      const std::vector<unsigned char> covariance_bytes = select.blob(8);
      if (!covariance_bytes.empty()) {
        const std::string what = "contact " + std::to_string(select.integer(9)) + "'s covariance";
        const Eigen::VectorXd covariance = doublesOf(covariance_bytes, file, what);
        if (covariance.size() != 9)
          throw FileError({file, std::nullopt, std::nullopt},
                          what + ": expected 9 values, got " + std::to_string(covariance.size()));
        contact.covariance = Eigen::Map<const Matrix3>(covariance.data());
        contact.covariance_complete = true;
      }
      contacts.push_back(contact);
    }
  }
  return contacts;
}

void editContacts(const std::filesystem::path& file, const std::vector<long long>& numbers,
                  ContactEdit edit) {
  const Database db = openExisting(file);
  execute(db.get(), file, "BEGIN", "editing the session");
  insertEdits(db.get(), file, numbers, edit);
  execute(db.get(), file, "COMMIT", "editing the session");
}

void deleteContact(const std::filesystem::path& file, long long number) {
  editContacts(file, {number}, ContactEdit::kDelete);
}

SessionPlayback::SessionPlayback(const std::filesystem::path& file)
    : file_(file), db_(openExisting(file)), info_(infoOf(db_.get(), file_)) {
  Statement table(db_.get(), file_,
                  "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'frame_kept'");
  with_kept_regions_ = table.step();
}

cv::Mat SessionPlayback::imageOf(const std::vector<unsigned char>& bytes, const std::string& what) const {
  if (bytes.empty()) return {};
  if (!isFrameImage(bytes)) return cv::imdecode(bytes, cv::IMREAD_COLOR);
  try {
    return decodeFrameImage(bytes);
  } catch (const std::invalid_argument& error) {
    throw FileError({file_, std::nullopt, std::nullopt}, what + ": " + error.what());
  }
}

std::optional<SessionPlayback::Kept> SessionPlayback::keptRegions(std::int64_t seq) {
  if (!with_kept_regions_) return std::nullopt;
  Statement select(db_.get(), file_, "SELECT * FROM frame_kept WHERE seq = ?1");
  select.bind(1, seq);
  if (!select.step()) return std::nullopt;
  Kept kept;
  kept.size = cv::Size(static_cast<int>(select.integer(1)), static_cast<int>(select.integer(2)));
  const auto rect = [&](int column) {
    return cv::Rect(static_cast<int>(select.integer(column)), static_cast<int>(select.integer(column + 1)),
                    static_cast<int>(select.integer(column + 2)),
                    static_cast<int>(select.integer(column + 3)));
  };
  kept.regions = {rect(3), rect(7)};
  kept.left_levels = {select.real(11), select.integer(12)};
  kept.right_levels = {select.real(13), select.integer(14)};
  const cv::Rect whole(cv::Point(0, 0), kept.size);
  for (const cv::Rect& region : {kept.regions.left, kept.regions.right}) {
    if (kept.size.width <= 0 || kept.size.height <= 0 || region.width < 0 || region.height < 0 ||
        (region & whole) != region) {
      throw FileError(
          {file_, std::nullopt, std::nullopt},
          "event " + std::to_string(seq) +
              ": expected kept regions inside the frame's size (frame_kept), got a region outside it");
    }
  }
  return kept;
}

SessionPlayback::~SessionPlayback() = default;

void SessionPlayback::checkRendered(const vision::StereoFrame& frame) {
  if (!expected_hash_ || static_cast<std::int64_t>(pixelsHash(frame)) != *expected_hash_) {
    throw FileError(
        {file_, std::nullopt, std::nullopt},
        "frame " + std::to_string(frame.index) +
            " does not render as it was recorded (the simulator has changed since); replay this session with "
            "the version that recorded it, " +
            info_.config.tool_version);
  }
}

std::vector<glove::PoseRecording> SessionPlayback::calibrationPoses() {
  std::vector<glove::PoseRecording> poses;
  Statement select(db_.get(), file_, "SELECT pose, raw FROM calibration_sample ORDER BY rowid");
  while (select.step()) {
    const std::string pose = select.text(0);
    if (poses.empty() || poses.back().pose != pose) poses.push_back({pose, {}});
    poses.back().raw.push_back(doublesOf(select.blob(1), file_, "calibration pose '" + pose + "'"));
  }
  return poses;
}

std::optional<std::vector<calibration::Touch>> SessionPlayback::calibrationTouches() {
  return readTouches("calibration_touch", "calibration touch ");
}

std::optional<std::vector<calibration::Touch>> SessionPlayback::closingTouches() {
  return readTouches("closing_touch", "closing touch ");
}

std::optional<std::vector<calibration::Touch>> SessionPlayback::readTouches(const std::string& table,
                                                                            const std::string& what) {
  Statement exists(db_.get(), file_, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1");
  exists.bind(1, table);
  if (!exists.step()) return std::nullopt;
  std::vector<calibration::Touch> touches;
  const std::string sql =
      "SELECT touch, finger, target_kind, dot, target, t_ns, raw, band FROM " + table + " ORDER BY rowid";
  Statement select(db_.get(), file_, sql.c_str());
  std::int64_t current = -1;
  while (select.step()) {
    const std::string where = what + std::to_string(select.integer(0) + 1);
    if (select.integer(0) != current) {
      current = select.integer(0);
      calibration::Touch touch;
      if (select.integer(1) < 0 || select.integer(1) >= hand::kFingerCount || select.integer(2) < 0 ||
          select.integer(2) > 1) {
        throw FileError({file_, std::nullopt, std::nullopt},
                        where + ": expected a finger 0 to 4 and a target kind 0 or 1");
      }
      touch.finger = static_cast<hand::Finger>(select.integer(1));
      touch.target.kind = static_cast<calibration::TouchTarget::Kind>(select.integer(2));
      touch.target.dot = static_cast<int>(select.integer(3));
      const Eigen::VectorXd target = doublesOf(select.blob(4), file_, where + " (its target)");
      if (target.size() != 6)
        throw FileError({file_, std::nullopt, std::nullopt}, where + ": expected a target of 6 values");
      touch.target.p_world = target.head<3>();
      touch.target.n_world = target.tail<3>();
      touches.push_back(std::move(touch));
    }
    const Eigen::VectorXd band = doublesOf(select.blob(7), file_, where + " (the band's pose)");
    if (band.size() != 16)
      throw FileError({file_, std::nullopt, std::nullopt}, where + ": expected a band pose of 16 values");
    calibration::TouchSample sample;
    sample.time = Timestamp(std::chrono::nanoseconds(select.integer(5)));
    sample.raw = doublesOf(select.blob(6), file_, where + " (a glove sample)");
    sample.T_world_band.matrix() = Eigen::Map<const Eigen::Matrix4d>(band.data());
    touches.back().samples.push_back(std::move(sample));
  }
  return touches;
}

std::optional<explore::ExplorationPlayback::Event> SessionPlayback::next() {
  Statement select(db_.get(), file_,
                   "SELECT seq, kind, t_ns, glove_raw, glove_contact, frame_index, left_png, right_png, "
                   "truth, visible, pixels_hash"
                   " FROM event WHERE seq >= ?1 ORDER BY seq LIMIT 1");
  select.bind(1, static_cast<std::int64_t>(next_sequence_));
  if (!select.step()) return std::nullopt;
  next_sequence_ = select.integer(0) + 1;
  const Timestamp time(std::chrono::nanoseconds(select.integer(2)));
  const std::string where = "event " + std::to_string(select.integer(0));
  if (select.integer(1) == 2) {
    Statement pose(db_.get(), file_, "SELECT pose FROM wrist_pose WHERE seq = ?1");
    pose.bind(1, select.integer(0));
    const Eigen::VectorXd values =
        pose.step() ? doublesOf(pose.blob(0), file_, where + " (a wrist pose)") : Eigen::VectorXd();
    if (values.size() != 16 || !values.allFinite())
      throw FileError({file_, std::nullopt, std::nullopt},
                      where + ": expected a wrist pose of 16 finite values");
    explore::WristPose wrist;
    wrist.time = time;
    wrist.T_world_wrist.matrix() = Eigen::Map<const Eigen::Matrix4d>(values.data());
    if (!isRotation(wrist.T_world_wrist.linear()))
      throw FileError({file_, std::nullopt, std::nullopt},
                      where + ": the wrist pose is not a rigid transform");
    return wrist;
  }
  if (select.integer(1) == 0) {
    glove::GloveSample sample;
    sample.time = time;
    sample.raw = doublesOf(select.blob(3), file_, where + " (a glove sample)");
    const std::vector<unsigned char> contact = select.blob(4);
    if (contact.size() != hand::kFingerCount) {
      throw FileError({file_, std::nullopt, std::nullopt},
                      where + ": expected " + std::to_string(hand::kFingerCount) + " switch states");
    }
    for (int f = 0; f < hand::kFingerCount; ++f) {
      if (contact[f] <= 1) sample.contact[f] = contact[f] == 1;
    }
    return sample;
  }
  vision::StereoFrame frame;
  frame.time = time;
  frame.index = select.integer(5);
  expected_hash_.reset();
  if (!select.isNull(10)) {
    expected_hash_ = select.integer(10);  // recorded as rendered: no pixels
  } else if (const std::optional<Kept> kept = keptRegions(select.integer(0))) {
    for (int image = 0; image < 2; ++image) {
      const char* camera = image == 0 ? "left" : "right";
      const cv::Rect& region = image == 0 ? kept->regions.left : kept->regions.right;
      cv::Mat& out = image == 0 ? frame.left : frame.right;
      out = cv::Mat::zeros(kept->size, CV_8UC3);
      if (region.area() == 0) continue;
      const cv::Mat pixels =
          imageOf(select.blob(6 + image), where + " (the " + camera + " camera's kept region)");
      if (pixels.size() != region.size()) {
        throw FileError(
            {file_, std::nullopt, std::nullopt},
            where + ": expected an image of " + std::to_string(region.width) + " x " +
                std::to_string(region.height) + " for the " + camera + " camera's kept region, got " +
                (pixels.empty() ? std::string("none")
                                : std::to_string(pixels.cols) + " x " + std::to_string(pixels.rows)));
      }
      pixels.copyTo(out(region));
    }
    frame.kept = vision::FrameRead{kept->regions, kept->left_levels, kept->right_levels};
  } else {
    for (int image = 0; image < 2; ++image) {
      cv::Mat& out = image == 0 ? frame.left : frame.right;
      out = imageOf(select.blob(6 + image), where + " (the " + (image == 0 ? "left" : "right") + " camera)");
      if (out.empty()) {
        throw FileError({file_, std::nullopt, std::nullopt},
                        where + ": expected an image (PNG or HXZ1) for the " +
                            (image == 0 ? "left" : "right") + " camera");
      }
    }
  }
  if (!select.isNull(8)) {
    const Eigen::VectorXd truth = doublesOf(select.blob(8), file_, where + " (the true band pose)");
    if (truth.size() != 16)
      throw FileError({file_, std::nullopt, std::nullopt},
                      where + ": expected 16 values for the true band pose");
    Transform3 T;
    T.matrix() = Eigen::Map<const Eigen::Matrix4d>(truth.data());
    frame.T_left_band_true = T;
  }
  if (!select.isNull(9)) frame.band_visible_true = select.integer(9) != 0;
  return frame;
}

}  // namespace hx::record
