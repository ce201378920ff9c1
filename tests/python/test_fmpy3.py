"""Every FMU in dist/fmi3 as a third-party FMI 3.0 importer sees it: fmpy validates it and
simulates its default experiment in Co-Simulation and Model Exchange (CVode), each agreeing with
the FMI 2.0 build of the same model (one binary, one core: only the C ABI differs), and fmpy's
own FMI 3.0 calls hit the FMU's state machine."""
import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import DIST, DIST3


def outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]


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
    names = outputs(md)
    # Same binary, same integrator and the same call sequence from fmpy: the results must be the
    # same to round-off. ME goes through CVode on both sides with the same settings, so they are
    # compared bit for bit as well (a difference would be a different ABI translation).
    r3 = fmpy.simulate_fmu(str(fmu3), fmi_type=kind, output=names)
    r2 = fmpy.simulate_fmu(str(twin(fmu3)), fmi_type=kind, output=names)
    assert r3["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    assert len(r3) == len(r2)
    for name in names:
        assert np.all(np.isfinite(r3[name])), name
        np.testing.assert_array_equal(r3[name], r2[name], err_msg=name)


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
    vrs = [v.valueReference for v in md.modelVariables
           if v.causality == "output" and v.type == "Float64"]
    h = float(md.defaultExperiment.stepSize)
    s.instantiate()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
    saved = s.getFMUState()
    blob = s.serializeFMUState(saved)
    s.freeFMUState(saved)
    s.doStep(currentCommunicationPoint=h, communicationStepSize=h)
    first = s.getFloat64(vrs)
    s.doStep(currentCommunicationPoint=2 * h, communicationStepSize=h)
    state = s.deserializeFMUState(blob)
    s.setFMUState(state)
    s.doStep(currentCommunicationPoint=h, communicationStepSize=h)
    assert s.getFloat64(vrs) == first
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()
