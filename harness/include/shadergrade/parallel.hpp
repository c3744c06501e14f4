// Running a few tasks at once on helper threads that outlive the call.
//
// A compare on two cores hands work to a second thread three times in 20 ms
// (decoding, FLIP's second band, the mask). A thread made for each, or a
// sleeping one woken for each, starts on the caller's core on kernels that
// pack threads together (virtual machines save their idle cores that way),
// and the two share that core until the scheduler moves one, a tick later:
// most of FLIP's second band was lost to that. The helpers here are made
// once per process and, between tasks, wait busily for a few milliseconds
// before they sleep, as OpenMP's do, so that tasks handed over in quick
// succession run where the helper already is.
#pragma once

#include <functional>
#include <vector>

namespace sg {

// Runs every task, the first on the calling thread and the others on at most
// `threads - 1` helpers at once, and returns when all are done. A task that
// no helper has started when the caller is free runs on the caller, so a
// call from inside a task, or where no thread can be made, still completes
// (on fewer threads). The first exception a task throws is rethrown here,
// after every task has ended.
//
// The helpers are made when first needed. After a fork the child makes its
// own: those of the parent do not exist there.
void run_in_parallel(const std::vector<std::function<void()>>& tasks, int threads);

}  // namespace sg
