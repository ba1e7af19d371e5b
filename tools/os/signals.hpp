#pragma once
// Process-wide set-up of signals and standard streams, and the stop flag that every long loop
// of formsim checks (docs/security.md, "Signals and streams").

namespace formsim::os {

/// First thing in main, before any file is opened: opens /dev/null onto descriptors 0, 1
/// and 2 where they are closed, so that no file formsim opens later gets one of those numbers
/// (progress text written to stderr would otherwise land in an output file); then ignores
/// SIGPIPE process-wide, so that a reader that went away (`formsim ... 2>&1 | head -1`, an
/// ffmpeg that exited) gives EPIPE on that write instead of killing the run.
void setUpProcess();

/// While one exists, SIGINT and SIGTERM set the stop flag instead of ending the process
/// (SA_RESTART: a plain file write is not cut short; poll and waits see EINTR). They nest, on
/// any thread: the outermost one is a stop session. Its construction forgets any earlier stop
/// request, so a stop ends everything inside the session (every run of a `challenge`, not
/// only the current one), and the previous handlers come back when it is destroyed.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

/// The signal that asked formsim to stop (SIGINT, SIGTERM), 0 when none; async-signal-safe.
int stopSignal();
/// Forgets a stop request. (A new outermost StopSignals does this itself.)
void clearStopSignal();

/// Sleeps `ms` milliseconds, or less when a stop is requested meanwhile (checked every 20 ms).
void sleepUnlessStopped(int ms);

/// Writes all of [data, data + size) to a pipe or stream descriptor, waiting in poll() at most
/// `slice_ms` at a time and checking stopSignal() between waits, so that a reader that stopped
/// reading never blocks formsim past a stop request. Returns 0, an errno value (EPIPE: the
/// reader is gone), or -1 when a stop was requested before everything was written. SIGPIPE is
/// blocked in the calling thread meanwhile, so EPIPE is returned even where SIGPIPE is not
/// ignored (a program using formsim as a library).
int writeAllUnlessStopped(int fd, const void* data, unsigned long size, int slice_ms = 200);

}  // namespace formsim::os
