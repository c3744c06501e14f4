// Running a few tasks at once on helper threads that outlive the call.
//
// A compare on two cores hands work to a second thread three times in 20 ms
// (decoding, FLIP's second band, the mask). On kernels that pack threads onto
// few cores (virtual machines keep their idle cores asleep that way), a new
// thread starts on its maker's core and the two share it until the scheduler
// moves one, up to a tick later: timestamps showed most of FLIP's second band
// lost to that. A helper that has run before is woken where it ran, so the
// helpers here are made once per process and sleep between tasks.
#pragma once

#include <functional>
#include <vector>

namespace sg {

// Runs every task and returns when all are done: the calling thread and at
// most `threads - 1` helpers take them in turn. The caller works too, so a
// call from inside a task, or where no thread can be made, still completes
// (on fewer threads). The first exception a task throws, in the tasks'
// order, is rethrown here after every task has ended.
//
// The helpers are made when first needed. After a fork the child makes its
// own: those of the parent do not exist there.
void run_in_parallel(const std::vector<std::function<void()>>& tasks, int threads);

}  // namespace sg
