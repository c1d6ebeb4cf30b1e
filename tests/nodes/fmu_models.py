"""FMUs built at test time (offline) with pythonfmu3 (FMI 3.0) and pythonfmu (FMI 2.0), and
their Python twins.

The model is a fan drive whose supply current follows its speed command with a first-order
lag, discretised exactly for a zero-order-held input over each communication step:

    I(t₀) = k·u(t₀)                               (steady state at initialisation)
    I(tᵢ₊₁) = I(tᵢ) + (1 − exp(−h/τ))·(k·u(tᵢ) − I(tᵢ)),   h = tᵢ₊₁ − tᵢ

so that the FMU and :func:`twin` compute the same sequence (to rounding).
"""

from __future__ import annotations

import io
import re
import zipfile
from pathlib import Path

import numpy as np

FMI3_SOURCE = '''
import math
from pythonfmu3 import Fmi3Causality, Fmi3Slave, Fmi3Variability, Float64
from pythonfmu3.unit import Unit


class {name}(Fmi3Slave):
    author = "powergraph tests"
    description = "fan drive: first-order current lag on the speed command"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.k_gain = 0.05
        self.tau_s = 2.0
        self.speed_cmd = 0.0
        self.{output} = 0.0
        self.register_units([Unit("{unit}", {dimension})])
        self.register_variable(Float64("time", causality=Fmi3Causality.independent,
                                       variability=Fmi3Variability.continuous))
        self.register_variable(Float64("k_gain", causality=Fmi3Causality.parameter,
                                       variability=Fmi3Variability.tunable))
        self.register_variable(Float64("tau_s", causality=Fmi3Causality.parameter,
                                       variability=Fmi3Variability.tunable))
        self.register_variable(Float64("speed_cmd", causality=Fmi3Causality.input))
        self.register_variable(Float64("{output}", causality=Fmi3Causality.output, unit="{unit}"))

    def exit_initialization_mode(self):
        self.{output} = self.k_gain * self.speed_cmd

    def do_step(self, current_time, step_size):
        if current_time >= float("{fail_after_s}"):
            return False
        a = 1.0 - math.exp(-step_size / self.tau_s)
        self.{output} = self.{output} + a * (self.k_gain * self.speed_cmd - self.{output})
        return True
'''

FMI2_SOURCE = '''
import math
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class {name}(Fmi2Slave):
    author = "powergraph tests"
    description = "fan drive: first-order current lag on the speed command"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.k_gain = 0.05
        self.tau_s = 2.0
        self.speed_cmd = 0.0
        self.{output} = 0.0
        self.register_variable(Real("k_gain", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable))
        self.register_variable(Real("tau_s", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable))
        self.register_variable(Real("speed_cmd", causality=Fmi2Causality.input))
        self.register_variable(Real("{output}", causality=Fmi2Causality.output))

    def exit_initialization_mode(self):
        self.{output} = self.k_gain * self.speed_cmd

    def do_step(self, current_time, step_size):
        if current_time >= float("{fail_after_s}"):
            return False
        a = 1.0 - math.exp(-step_size / self.tau_s)
        self.{output} = self.{output} + a * (self.k_gain * self.speed_cmd - self.{output})
        return True
'''

DIMENSIONS = {"A": "A=1", "W": "kg=1, m=2, s=-3", "kW": "kg=1, m=2, s=-3, factor=1000.0",
              "V": "kg=1, m=2, s=-3, A=-1"}


def build_fmu(folder: Path, version: str = "3.0", name: str = "Fan", output: str = "I_motor",
              unit: str = "A", fail_after_s: float = float("inf")) -> Path:
    """Build ``folder/<name>.fmu`` (FMI ``version``) whose output ``output`` is in ``unit``.

    The FMI 2.0 builder writes no units: the unit and its definition are added to the model
    description afterwards (as a Modelica tool writes them).
    """
    folder.mkdir(parents=True, exist_ok=True)
    script = folder / f"{name}.py"
    if version == "3.0":
        from pythonfmu3.builder import FmuBuilder

        script.write_text(FMI3_SOURCE.format(name=name, output=output, unit=unit,
                                             dimension=DIMENSIONS[unit], fail_after_s=fail_after_s))
        return Path(FmuBuilder.build_FMU(script, dest=folder))
    from pythonfmu.builder import FmuBuilder as Fmi2Builder

    script.write_text(FMI2_SOURCE.format(name=name, output=output, fail_after_s=fail_after_s))
    path = Path(Fmi2Builder.build_FMU(script, dest=folder))
    _add_fmi2_unit(path, output, unit)
    return path


def _add_fmi2_unit(path: Path, output: str, unit: str) -> None:
    with zipfile.ZipFile(path) as z:
        files = {info.filename: z.read(info) for info in z.infolist()}
    xml = files["modelDescription.xml"].decode()
    base = " ".join(f'{k.strip()}="{v.strip()}"' for k, v in
                    (part.split("=") for part in DIMENSIONS[unit].split(",")))
    anchor = "<LogCategories>" if "<LogCategories>" in xml else "<ModelVariables>"
    xml = xml.replace(anchor, f'<UnitDefinitions><Unit name="{unit}"><BaseUnit {base}/></Unit>'
                              f"</UnitDefinitions>\n{anchor}", 1)  # FMI 2.0: units come first
    xml = re.sub(rf'(name="{output}"[^>]*>\s*<Real)', rf'\1 unit="{unit}"', xml, count=1)
    files["modelDescription.xml"] = xml.encode()
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
        for filename, data in files.items():
            z.writestr(filename, data)
    path.write_bytes(buffer.getvalue())


def twin(time_s: np.ndarray, speed: np.ndarray, k_gain: float = 0.05, tau_s: float = 2.0) -> np.ndarray:
    """The same model in Python: the output at every grid point."""
    out = np.empty(time_s.size)
    out[0] = k_gain * speed[0]
    for i in range(1, time_s.size):
        a = 1.0 - np.exp(-(time_s[i] - time_s[i - 1]) / tau_s)
        out[i] = out[i - 1] + a * (k_gain * speed[i - 1] - out[i - 1])
    return out
