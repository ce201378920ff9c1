"""fmpy side of the fmi-rs cross-check (run by tests/fmi_rs.rs with the project's venv Python).

    python reference.py cs FMU START STOP TOLERANCE|none STEP NAME...
    python reference.py me FMU START STOP TOLERANCE|none STEP NSTEPS EVERY NAME...

Prints one line per recorded row: time then the named outputs, each as the 16 hex digits of
the IEEE-754 bit pattern, so the comparison on the Rust side is bit for bit (no decimal
round trip). Both modes must make exactly the calls, with exactly the arguments, that the
Rust test makes through fmi-rs:

cs  fmpy.simulate_fmu (Co-Simulation) over [START, STOP] with output_interval = STEP: fmpy's
    own master loop (setupExperiment, enter/exit initialisation, doStep on the grid
    START + n * STEP, fmi2GetReal of the outputs after every step).
me  a hand-written classic RK4 on fmpy.fmi2.FMU2Model with NSTEPS fixed steps of STEP
    (t_n = START + n * STEP), recording every EVERY-th step, the same arithmetic, element by
    element, as the Rust test.
"""
import shutil
import struct
import sys

import numpy as np


def bits(x: float) -> str:
    return struct.pack(">d", float(x)).hex()


def emit(rows) -> None:
    out = sys.stdout
    for row in rows:
        out.write(" ".join(bits(v) for v in row))
        out.write("\n")


def run_cs(fmu, start, stop, tol, step, names):
    import fmpy

    result = fmpy.simulate_fmu(
        fmu,
        fmi_type="CoSimulation",
        start_time=start,
        stop_time=stop,
        relative_tolerance=tol,
        output=names,
        output_interval=step,
    )
    emit([[row["time"]] + [row[n] for n in names] for row in result])


def run_me(fmu, start, stop, tol, h, nsteps, every, names):
    import fmpy
    from fmpy.fmi2 import FMU2Model, fmi2Real
    from ctypes import POINTER

    md = fmpy.read_model_description(fmu)
    unzipdir = fmpy.extract(fmu)
    by_name = {v.name: v for v in md.modelVariables}
    vrs = [by_name[n].valueReference for n in names]
    nx = len(md.derivatives)

    m = FMU2Model(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.modelExchange.modelIdentifier,
        instanceName="fmpy_me",
    )
    m.instantiate()
    m.setupExperiment(tolerance=tol, startTime=start, stopTime=stop)
    m.enterInitializationMode()
    m.exitInitializationMode()

    def event_iteration():
        while True:
            need, terminate, *_ = m.newDiscreteStates()
            if terminate:
                raise RuntimeError("FMU requested termination in event mode")
            if not need:
                break

    event_iteration()
    m.enterContinuousTimeMode()

    def ptr(a):
        return a.ctypes.data_as(POINTER(fmi2Real))

    x = np.zeros(nx)
    m.getContinuousStates(ptr(x), nx)

    def f(t, xs):
        xs = np.ascontiguousarray(xs, dtype=np.float64)
        d = np.zeros(nx)
        m.setTime(t)
        m.setContinuousStates(ptr(xs), nx)
        m.getDerivatives(ptr(d), nx)
        return d

    rows = [[start] + list(m.getReal(vrs))]
    h2 = 0.5 * h
    h6 = h / 6.0
    for n in range(nsteps):
        t = start + n * h
        t1 = start + (n + 1) * h
        k1 = f(t, x)
        k2 = f(t + h2, x + h2 * k1)
        k3 = f(t + h2, x + h2 * k2)
        k4 = f(t1, x + h * k3)
        x = x + h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        m.setTime(t1)
        m.setContinuousStates(ptr(x), nx)
        enter_event, terminate = m.completedIntegratorStep(True)
        if terminate:
            raise RuntimeError(f"FMU requested termination at t = {t1}")
        if enter_event:
            m.enterEventMode()
            event_iteration()
            m.enterContinuousTimeMode()
            m.getContinuousStates(ptr(x), nx)
        if (n + 1) % every == 0:
            rows.append([t1] + list(m.getReal(vrs)))
    m.terminate()
    m.freeInstance()
    shutil.rmtree(unzipdir, ignore_errors=True)
    emit(rows)


def main() -> int:
    mode, fmu = sys.argv[1], sys.argv[2]
    start, stop = float(sys.argv[3]), float(sys.argv[4])
    tol = None if sys.argv[5] == "none" else float(sys.argv[5])
    step = float(sys.argv[6])
    if mode == "cs":
        run_cs(fmu, start, stop, tol, step, sys.argv[7:])
    elif mode == "me":
        run_me(fmu, start, stop, tol, step, int(sys.argv[7]), int(sys.argv[8]), sys.argv[9:])
    else:
        raise SystemExit(f"unknown mode {mode}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
