#include "io/log_writer.h"

#include <fcntl.h>
#include <google/protobuf/stubs/common.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "io/input_error.h"
#include "io/log_framing.h"
#include "io/proto_convert.h"

namespace hypark {

namespace {

std::string utcNowIso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

LogWriter::LogWriter(const std::string& path) : path_(path), writing_path_(partialPath(path)) {
  // A device or pipe is written in place: renaming a file over it would
  // replace the device itself.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    writing_path_ = path;
    fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) throw OutputError("cannot write log " + path_ + ": " + std::strerror(errno));
    return;
  }
  // No O_TRUNC before the lock is ours: the file may be another writer's.
  // The lock is on the inode, and the holder renames or removes that inode
  // at its end; a lock taken on a name that has moved on is retried.
  for (;;) {
    fd_ = ::open(writing_path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError("cannot write log " + path_ + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw OutputError("cannot write log " + path_ + ": another hypark is writing it (" + writing_path_ +
                          " is locked)");
      throw OutputError("cannot write log " + path_ + ": cannot lock " + writing_path_ + ": " + std::strerror(err));
    }
    struct stat held {};
    struct stat named {};
    if (::fstat(fd_, &held) == 0 && ::stat(writing_path_.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino)
      return;
    ::close(fd_);
    fd_ = -1;
  }
}

LogWriter::~LogWriter() {
  if (fd_ < 0) return;
  // Not finished: a run refused after it began (or a failed write). Its
  // partial log goes, while the lock still guards the name; an untouched,
  // non-empty partial file of an earlier, killed run stays.
  if (!finished_ && writing_path_ != path_) {
    struct stat st {};
    if (started_ || (::fstat(fd_, &st) == 0 && st.st_size == 0)) ::unlink(writing_path_.c_str());
  }
  ::close(fd_);
}

void LogWriter::finish() {
  if (finished_) return;
  if (writing_path_ != path_ && ::rename(writing_path_.c_str(), path_.c_str()) != 0)
    throw OutputError("cannot write log " + path_ + ": cannot rename " + writing_path_ +
                      " to it: " + std::strerror(errno));
  finished_ = true;
}

namespace {

// Arguments are file names in whatever encoding the shell used; proto3
// would refuse to read back non-UTF-8 strings, so they are stored repaired.
pb::LogRecord headerRecord(const std::vector<std::string>& argv, const std::string& hypark_version,
                           const std::string& sumo_version) {
  pb::LogRecord rec;
  pb::Header* h = rec.mutable_header();
  h->set_format_version(kLogFormatVersion);
  h->set_hypark_version(validUtf8(hypark_version));
  h->set_protobuf_version(google::protobuf::internal::VersionString(GOOGLE_PROTOBUF_VERSION));
  h->set_sumo_version(validUtf8(sumo_version));
  for (const std::string& a : argv) h->add_command_line(validUtf8(a));
  h->set_created_utc(utcNowIso8601());
  return rec;
}

}  // namespace

void LogWriter::writeHeader(const std::vector<std::string>& argv, const std::string& hypark_version,
                            const std::string& sumo_version) {
  writeRecord(headerRecord(argv, hypark_version, sumo_version).SerializeAsString());
  header_written_ = true;
}

void LogWriter::writeRunHeader(const std::vector<std::string>& argv, const std::string& hypark_version,
                               const std::string& sumo_version, const ScenarioSpec& scenario,
                               const std::vector<std::string>& sumo_args) {
  pb::LogRecord rec = headerRecord(argv, hypark_version, sumo_version);
  pb::Header* h = rec.mutable_header();
  *h->mutable_scenario() = toProto(scenario);
  for (const std::string& a : sumo_args) h->add_sumo_args(validUtf8(a));
  h->set_seed(scenario.seed);
  writeRecord(rec.SerializeAsString());
  header_written_ = true;
}

void LogWriter::writeTakeOver(const TakeOver& take_over) {
  if (!header_written_) throw std::logic_error("LogWriter::writeTakeOver before the header");
  pb::LogRecord rec;
  *rec.mutable_take_over() = toProto(take_over);
  if (!vehicle_.empty()) rec.set_vehicle(vehicle_);
  writeRecord(rec.SerializeAsString());
}

void LogWriter::writeTrajectory(const Trajectory& trajectory, double t_s) {
  if (!header_written_) throw std::logic_error("LogWriter::writeTrajectory before the header");
  pb::LogRecord rec;
  *rec.mutable_trajectory() = toProto(trajectory, t_s);
  if (!vehicle_.empty()) rec.set_vehicle(vehicle_);
  writeRecord(rec.SerializeAsString());
}

void LogWriter::writeStep(const RunStep& step) {
  if (!header_written_) throw std::logic_error("LogWriter::writeStep before the header");
  pb::LogRecord rec;
  *rec.mutable_step() = toProto(step);
  if (!vehicle_.empty()) rec.set_vehicle(vehicle_);
  writeRecord(rec.SerializeAsString());
}

void LogWriter::writeOutcome(const RunOutcome& outcome) {
  if (!header_written_) throw std::logic_error("LogWriter::writeOutcome before the header");
  pb::LogRecord rec;
  *rec.mutable_outcome() = toProto(outcome);
  if (!vehicle_.empty()) rec.set_vehicle(vehicle_);
  writeRecord(rec.SerializeAsString());
}

void LogWriter::writePlan(const PlanProblem& problem, const HybridConfig& config, const PlanResult& result,
                          double t_s) {
  if (!header_written_) throw std::logic_error("LogWriter::writePlan before writeHeader");
  pb::LogRecord rec;
  pb::Plan* plan = rec.mutable_plan();
  *plan->mutable_request() = toProto(problem);
  *plan->mutable_config() = toProto(config);
  *plan->mutable_result() = toProto(result);
  plan->set_t_s(t_s);
  if (!vehicle_.empty()) rec.set_vehicle(vehicle_);
  writeRecord(rec.SerializeAsString());
}

void LogWriter::writeWorld(const WorldSpec& world, double t_s) {
  if (!header_written_) throw std::logic_error("LogWriter::writeWorld before writeHeader");
  pb::LogRecord rec;
  *rec.mutable_world() = toProto(world);
  rec.mutable_world()->set_t_s(t_s);
  if (!vehicle_.empty()) rec.set_vehicle(vehicle_);
  writeRecord(rec.SerializeAsString());
}

void LogWriter::write(const pb::LogRecord& record) {
  if (!header_written_ && !record.has_header())
    throw std::logic_error("LogWriter::write: the first record is no header");
  // A header read from a version-1 log would not match the framing it now gets.
  if (record.has_header() && record.header().format_version() != kLogFormatVersion) {
    pb::LogRecord current = record;
    current.mutable_header()->set_format_version(kLogFormatVersion);
    writeRecord(current.SerializeAsString());
  } else {
    writeRecord(record.SerializeAsString());
  }
  header_written_ = true;
}

void LogWriter::writeRecord(const std::string& record_bytes) {
  if (finished_) throw std::logic_error("LogWriter: a record after finish()");
  // The framed record in one buffer and one write(): it reaches the kernel
  // whole or (on error) not at all in the common case.
  std::string buf;
  if (!started_) buf = kLogMagicV2;
  buf += frameRecordV2(record_bytes);
  if (!started_) {
    // A device (/dev/stdout, /dev/full) or a pipe cannot be truncated, and need not be.
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode) && ::ftruncate(fd_, 0) != 0)
      throw OutputError("cannot write log " + path_ + ": " + std::strerror(errno));
    started_ = true;
  }
  std::size_t done = 0;
  while (done < buf.size()) {
    const ssize_t n = ::write(fd_, buf.data() + done, buf.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw OutputError("cannot write log " + path_ + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace hypark
