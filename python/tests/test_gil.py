"""The solves release the GIL: another Python thread keeps running during one long call."""
import threading
import time

import bladerow as br
from conftest import rotor12_row


def test_main_thread_runs_during_a_solve(geometry):
    # One call of ~0.4-1 s (8 flutter searches of a 24-blade random row inside run_study).
    # With the GIL held for the call, the main thread's 2 ms sleeps could not return before
    # the call ends (about one wake-up); released, there are dozens.
    tuned = rotor12_row(24, dof="coupled")
    done = threading.Event()
    span = {}

    def solve():
        span["start"] = time.perf_counter()
        span["result"] = br.run_study(tuned, geometry, [{"field": "omega_alpha"}], [0.01], 8,
                                      seed=1, flutter_range=(0.3, 1.6, 20))
        span["end"] = time.perf_counter()
        done.set()

    worker = threading.Thread(target=solve)
    wakeups = []
    worker.start()
    while not done.is_set():
        time.sleep(0.002)
        wakeups.append(time.perf_counter())
    worker.join()
    assert span["result"].usable, span["result"].message
    inside = [t for t in wakeups if span["start"] + 0.02 < t < span["end"] - 0.02]
    assert span["end"] - span["start"] > 0.08
    assert len(inside) >= 5, (len(inside), span["end"] - span["start"])
