"""Every FMU in dist/fmi3 as a third-party FMI 3.0 importer sees it: fmpy validates it and
simulates its default experiment in Co-Simulation and Model Exchange (CVode), each agreeing with
the FMI 2.0 build of the same model (one binary, one core: only the C ABI differs), and fmpy's
own FMI 3.0 calls hit the FMU's state machine.

FMI 3.0 arrays (TorsionChain's element states `phi_elem`, `omega_elem`; FluidPipe's modes `q`,
`q_dot`) are the FMI 2.0 scalars `phi_1` ... / `q[1]` ...: element k of array `a` is the FMI 2.0
variable `a[k]`, or `<a without _elem>_k` (see `fmi2_name`)."""
from ctypes import POINTER, c_double

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import DIST, DIST3


def outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]


def arrays(md):
    """The Float64 array variables (outputs and locals), without derivatives."""
    return [v for v in md.modelVariables
            if v.type == "Float64" and v.shape and v.derivative is None]


def fmi2_name(array, k, names2):
    """The FMI 2.0 scalar that is element k (1-based) of the FMI 3.0 array `array`."""
    structured = f"{array}[{k}]"
    if structured in names2:
        return structured
    return f"{array.removesuffix('_elem')}_{k}"


def state_order_differs(md3, md2):
    """Whether the FMI 3.0 continuous states are a permutation of the FMI 2.0 order (arrays
    expanded from the ContinuousStateDerivative list) rather than the same order."""
    names2 = {v.name for v in md2.modelVariables}
    order3 = []
    for d in md3.derivatives:
        v = d.variable
        if v.shape:
            state = v.derivative.name
            order3 += [f"der({fmi2_name(state, k, names2)})" for k in range(1, v.shape[0] + 1)]
        else:
            order3.append(v.name)
    order2 = [d.variable.name for d in md2.derivatives]
    assert sorted(order3) == sorted(order2)
    return order3 != order2


def twin(fmu3):
    return DIST / fmu3.name


def test_validates(fmu3):
    assert validate_fmu(str(fmu3)) == []


def test_is_fmi3_with_both_interfaces(fmu3):
    md = fmpy.read_model_description(str(fmu3))
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is not None and md.modelExchange is not None
    assert md.instantiationToken


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
def test_default_experiment_equals_the_fmi2_build(fmu3, kind):
    md = fmpy.read_model_description(str(fmu3))
    md2 = fmpy.read_model_description(str(twin(fmu3)))
    names2 = {v.name for v in md2.modelVariables}
    shaped = {v.name for v in md.modelVariables if v.shape}
    scalars = [n for n in outputs(md) if n not in shaped]
    arrs = arrays(md)
    # Same binary, same integrator and the same call sequence from fmpy: the results must be the
    # same to round-off. Co-Simulation is compared bit for bit. ME goes through CVode on both
    # sides with the same settings: bit for bit too where the FMI 3.0 state order is the FMI 2.0
    # one (a difference would be a different ABI translation). TorsionChain's FMI 3.0 states
    # are a permutation of its FMI 2.0 states (angles, then speeds of the elements; FMI 2.0
    # interleaves them), so CVode's norms and dense LU sum in another order: round-off per
    # step, and both runs are CVode solutions at the same relative tolerance, so they agree to
    # that tolerance (of each signal's range); test_me_derivatives_equal_the_fmi2_build
    # checks the permuted right-hand side itself bit for bit.
    r3 = fmpy.simulate_fmu(str(fmu3), fmi_type=kind, output=scalars + [a.name for a in arrs])
    pairs = [(r3[n], n) for n in scalars]
    for a in arrs:
        for k in range(a.shape[0]):
            pairs.append((r3[a.name][:, k], fmi2_name(a.name, k + 1, names2)))
    r2 = fmpy.simulate_fmu(str(twin(fmu3)), fmi_type=kind, output=[n for _, n in pairs])
    assert r3["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    assert len(r3) == len(r2)
    exact = kind == "CoSimulation" or not state_order_differs(md, md2)
    tol = float(md.defaultExperiment.tolerance)
    for x3, name in pairs:
        assert np.all(np.isfinite(x3)), name
        if exact:
            np.testing.assert_array_equal(x3, r2[name], err_msg=name)
        else:
            scale = max(np.ptp(r2[name]), np.max(np.abs(r2[name])))
            np.testing.assert_allclose(x3, r2[name], rtol=0, atol=tol * scale, err_msg=name)


def test_me_derivatives_equal_the_fmi2_build(fmu3, tmp_path):
    """Model Exchange states and derivatives in the FMI 3.0 order are the FMI 2.0 ones permuted,
    bit for bit, at the initial state and at a perturbed state set through
    fmi3SetContinuousStates."""
    from fmpy.fmi2 import FMU2Model
    from fmpy.fmi3 import FMU3Model
    md3 = fmpy.read_model_description(str(fmu3))
    md2 = fmpy.read_model_description(str(twin(fmu3)))
    names2 = {v.name for v in md2.modelVariables}
    order2 = [d.variable.derivative.name for d in md2.derivatives]
    order3 = []
    for d in md3.derivatives:
        v = d.variable.derivative
        order3 += ([fmi2_name(v.name, k, names2) for k in range(1, v.shape[0] + 1)]
                   if v.shape else [v.name])
    perm = [order2.index(n) for n in order3]
    m3 = FMU3Model(guid=md3.instantiationToken, modelIdentifier=md3.modelExchange.modelIdentifier,
                   unzipDirectory=fmpy.extract(str(fmu3), unzipdir=str(tmp_path / "3")),
                   instanceName="me3")
    m2 = FMU2Model(guid=md2.guid, modelIdentifier=md2.modelExchange.modelIdentifier,
                   unzipDirectory=fmpy.extract(str(twin(fmu3)), unzipdir=str(tmp_path / "2")),
                   instanceName="me2")
    m3.instantiate()
    m3.enterInitializationMode(startTime=0.0)
    m3.exitInitializationMode()
    m3.updateDiscreteStates()
    m3.enterContinuousTimeMode()
    m2.instantiate()
    m2.setupExperiment(startTime=0.0)
    m2.enterInitializationMode()
    m2.exitInitializationMode()
    m2.newDiscreteStates()
    m2.enterContinuousTimeMode()
    n = len(perm)
    x3, x2 = np.zeros(n), np.zeros(n)
    m3.getContinuousStates(x3.ctypes.data_as(POINTER(c_double)), n)
    m2.getContinuousStates(x2.ctypes.data_as(POINTER(c_double)), n)
    np.testing.assert_array_equal(x3, x2[perm])
    rng = np.random.default_rng(15)
    y2 = x2 + rng.normal(scale=0.1, size=n)
    y3 = y2[perm].copy()
    m2.setContinuousStates(y2.ctypes.data_as(POINTER(c_double)), n)
    m3.setContinuousStates(y3.ctypes.data_as(POINTER(c_double)), n)
    d3, d2 = np.zeros(n), np.zeros(n)
    m3.getContinuousStateDerivatives(d3.ctypes.data_as(POINTER(c_double)), n)
    m2.getDerivatives(d2.ctypes.data_as(POINTER(c_double)), n)
    assert np.all(np.isfinite(d3))
    np.testing.assert_array_equal(d3, d2[perm])
    for m in (m3, m2):
        m.terminate()
        m.freeInstance()


def slave(fmu3, tmp_path, name="seq"):
    md = fmpy.read_model_description(str(fmu3))
    unzipped = fmpy.extract(str(fmu3), unzipdir=str(tmp_path))
    s = FMU3Slave(
        guid=md.instantiationToken,  # fmpy's name for the token, in FMI 3.0 too
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    return md, s


def test_calls_out_of_sequence_are_refused(fmu3, tmp_path):
    md, s = slave(fmu3, tmp_path)
    s.instantiate()
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    fixed = [v for v in md.modelVariables
             if v.causality == "parameter" and v.variability == "fixed" and v.type == "Float64"]
    with pytest.raises(FMICallException):
        s.setFloat64([fixed[0].valueReference], [1.0])
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    s.terminate()
    s.freeInstance()


def test_serialized_state_round_trip(fmu3, tmp_path):
    """Serialise after one step, run on, restore the deserialised state and repeat the step: the
    outputs are the same bits."""
    md, s = slave(fmu3, tmp_path)
    out = [v for v in md.modelVariables if v.causality == "output" and v.type == "Float64"]
    vrs = [v.valueReference for v in out]
    # An array's value reference stands for all its elements.
    n = sum(int(np.prod(v.shape)) if v.shape else 1 for v in out)
    h = float(md.defaultExperiment.stepSize)
    s.instantiate()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
    saved = s.getFMUState()
    blob = s.serializeFMUState(saved)
    s.freeFMUState(saved)
    s.doStep(currentCommunicationPoint=h, communicationStepSize=h)
    first = s.getFloat64(vrs, n)
    s.doStep(currentCommunicationPoint=2 * h, communicationStepSize=h)
    state = s.deserializeFMUState(blob)
    s.setFMUState(state)
    s.doStep(currentCommunicationPoint=h, communicationStepSize=h)
    assert s.getFloat64(vrs, n) == first
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()


# Structural parameters: TorsionChain's p and FluidPipe's n_modes size their arrays. Set in
# Configuration Mode, the FMI 3.0 FMU becomes the variant binary built for that size (same
# physics crate, same table builder), so it must reproduce the FMI 2.0 variant bit for bit.
RESIZED = [("TorsionChain", "p", 50, "TorsionChain_p50"),
           ("FluidPipe", "n_modes", 4, "FluidPipe_N4")]


def configured(fmu3, name, size, tmp_path, cls=FMU3Slave):
    md = fmpy.read_model_description(str(fmu3))
    vr = next(v.valueReference for v in md.modelVariables if v.name == name)
    interface = md.coSimulation if cls is FMU3Slave else md.modelExchange
    m = cls(guid=md.instantiationToken, modelIdentifier=interface.modelIdentifier,
            unzipDirectory=fmpy.extract(str(fmu3), unzipdir=str(tmp_path / "3")),
            instanceName="resized")
    m.instantiate()
    m.enterConfigurationMode()
    m.setUInt64([vr], [size])
    m.exitConfigurationMode()
    return md, m, vr


@pytest.mark.parametrize("model,name,size,variant", RESIZED, ids=[r[0] for r in RESIZED])
def test_structural_parameter_gives_the_variant_binary_in_co_simulation(model, name, size, variant,
                                                                       tmp_path):
    from fmpy.fmi2 import FMU2Slave
    md, s3, vr = configured(DIST3 / f"{model}.fmu", name, size, tmp_path)
    md2 = fmpy.read_model_description(str(DIST / f"{variant}.fmu"))
    s2 = FMU2Slave(guid=md2.guid, modelIdentifier=md2.coSimulation.modelIdentifier,
                   unzipDirectory=fmpy.extract(str(DIST / f"{variant}.fmu"),
                                               unzipdir=str(tmp_path / "2")),
                   instanceName="variant")
    names2 = {v.name: v.valueReference for v in md2.modelVariables}
    scalars = [v for v in md.modelVariables if v.causality == "output" and not v.shape]
    arrs = arrays(md)
    vr2 = [names2[v.name] for v in scalars] + [
        names2[fmi2_name(a.name, k, names2)] for a in arrs for k in range(1, size + 1)]
    vr3 = [v.valueReference for v in scalars] + [a.valueReference for a in arrs]
    h = float(md2.defaultExperiment.stepSize)
    steps = round(float(md2.defaultExperiment.stopTime) / h)
    s2.instantiate()
    s2.setupExperiment(startTime=0.0)
    s2.enterInitializationMode()
    s2.exitInitializationMode()
    s3.enterInitializationMode(startTime=0.0)
    s3.exitInitializationMode()
    assert s3.getUInt64([vr]) == [size]
    worst = 0.0
    for k in range(steps):
        y3 = s3.getFloat64(vr3, len(vr2))
        y2 = s2.getReal(vr2)
        assert y3 == y2, f"step {k}: FMI 3.0 with {name} = {size} differs from {variant}"
        s3.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        s2.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        worst = max(worst, max(abs(x) for x in y3))
    assert np.isfinite(worst) and worst > 0.0
    for m in (s3, s2):
        m.terminate()
        m.freeInstance()


@pytest.mark.parametrize("model,name,size,variant", RESIZED, ids=[r[0] for r in RESIZED])
def test_structural_parameter_sizes_the_model_exchange_states(model, name, size, variant, tmp_path):
    from fmpy.fmi2 import FMU2Model
    from fmpy.fmi3 import FMU3Model
    md3, m3, _ = configured(DIST3 / f"{model}.fmu", name, size, tmp_path, cls=FMU3Model)
    md2 = fmpy.read_model_description(str(DIST / f"{variant}.fmu"))
    m2 = FMU2Model(guid=md2.guid, modelIdentifier=md2.modelExchange.modelIdentifier,
                   unzipDirectory=fmpy.extract(str(DIST / f"{variant}.fmu"),
                                               unzipdir=str(tmp_path / "2")),
                   instanceName="variant")
    n = len(md2.derivatives)
    assert m3.getNumberOfContinuousStates() == n
    names2 = {v.name for v in md2.modelVariables}
    order2 = [d.variable.derivative.name for d in md2.derivatives]
    order3 = []
    for d in md3.derivatives:
        v = d.variable.derivative
        order3 += ([fmi2_name(v.name, k, names2) for k in range(1, size + 1)]
                   if v.shape else [v.name])
    perm = [order2.index(x) for x in order3]
    m3.enterInitializationMode(startTime=0.0)
    m3.exitInitializationMode()
    m3.updateDiscreteStates()
    m3.enterContinuousTimeMode()
    m2.instantiate()
    m2.setupExperiment(startTime=0.0)
    m2.enterInitializationMode()
    m2.exitInitializationMode()
    m2.newDiscreteStates()
    m2.enterContinuousTimeMode()
    x3, x2, d3, d2 = (np.zeros(n) for _ in range(4))
    y2 = np.random.default_rng(3).normal(scale=0.1, size=n)
    y3 = y2[perm].copy()
    m2.setContinuousStates(y2.ctypes.data_as(POINTER(c_double)), n)
    m3.setContinuousStates(y3.ctypes.data_as(POINTER(c_double)), n)
    m3.getContinuousStates(x3.ctypes.data_as(POINTER(c_double)), n)
    m3.getContinuousStateDerivatives(d3.ctypes.data_as(POINTER(c_double)), n)
    m2.getDerivatives(d2.ctypes.data_as(POINTER(c_double)), n)
    np.testing.assert_array_equal(x3, y3)
    assert np.all(np.isfinite(d3)) and np.any(d3 != 0.0)
    np.testing.assert_array_equal(d3, d2[perm])
    for m in (m3, m2):
        m.terminate()
        m.freeInstance()


def test_structural_parameter_is_set_only_in_configuration_mode(tmp_path):
    md, s = slave(DIST3 / "TorsionChain.fmu", tmp_path)
    p = next(v for v in md.modelVariables if v.name == "p")
    assert (p.type, p.causality, p.variability) == ("UInt64", "structuralParameter", "fixed")
    assert p.start == "4"  # fmpy reads no min/max for UInt64; the bounds 1..200 are tested below
    s.instantiate()
    with pytest.raises(FMICallException):
        s.setUInt64([p.valueReference], [8])  # Instantiated, not Configuration Mode
    with pytest.raises(FMICallException):
        s.exitConfigurationMode()
    s.enterConfigurationMode()
    for bad in (0, 201):
        with pytest.raises(FMICallException):
            s.setUInt64([p.valueReference], [bad])
    j = next(v for v in md.modelVariables if v.name == "J")
    with pytest.raises(FMICallException):
        s.setFloat64([j.valueReference], [0.1])  # only structural parameters here
    with pytest.raises(FMICallException):
        s.enterInitializationMode(startTime=0.0)
    s.setUInt64([p.valueReference], [7])
    s.exitConfigurationMode()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    phi = next(v for v in md.modelVariables if v.name == "phi_elem")
    assert len(s.getFloat64([phi.valueReference], 7)) == 7
    with pytest.raises(FMICallException):
        s.getFloat64([phi.valueReference], 4)  # the description's size is no longer the size
    with pytest.raises(FMICallException):
        s.getInt32([p.valueReference])  # p is a UInt64
    s.terminate()
    s.freeInstance()
