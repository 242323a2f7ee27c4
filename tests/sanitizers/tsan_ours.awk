# Counts the ThreadSanitizer reports in a process's stderr that involve our
# code (docs/robustness.md, "Stops"). Debian's libddsc is not instrumented:
# TSan sees none of its own loads and stores, only the calls it makes
# through TSan's interceptors (memcpy, free, pthread_mutex_destroy), and
# none of the atomics that order them, so two such calls look like a race.
# A report counts when one of its accesses (the stack under "Write of
# size", "Previous read of size", ...) starts, past TSan's own frames, in
# our binaries: our code racing anything, Cyclone's threads included. A
# report of another kind (a lock-order inversion, a signal-unsafe call)
# counts when any of its frames is ours. With -v show=1 it prints those
# reports (to stderr) as well.
function ours(line) { return line ~ /\([^ (]+\+0x[0-9a-f]+\)$/ && line !~ /\((\/[^ ]*\/)?lib[^ \/]*\+0x[0-9a-f]+\)$/ }
/^WARNING: ThreadSanitizer: / { inrep = 1; hit = 0; access = 0; race = ($0 ~ /data race|use-after-free/); text = "" }
!inrep { next }
{ text = text $0 "\n" }
/^WARNING: ThreadSanitizer: / { next }
/^  [A-Z][a-z]*( [a-z]+)* of size [0-9]+ at / { access = 1; next }
/^    #[0-9]+ / {
  if (!race) { if (ours($0)) hit = 1; next }
  if (!access || $0 ~ /libtsan\.so/) next
  if (ours($0)) hit = 1
  access = 0
  next
}
/^SUMMARY: ThreadSanitizer: / {
  if (hit) { n++; if (show) printf "%s", text > "/dev/stderr" }
  inrep = 0
}
END { print n + 0 }
