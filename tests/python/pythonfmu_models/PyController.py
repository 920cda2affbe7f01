"""A minimal pythonfmu controller for the kitesim tests (not a flight
controller: the template is templates/python-controller/).

The commands are computed from the current inputs in the getters, so
they are the values of this instant: kitesim sets the inputs, then reads
the commands at each communication point (pythonfmu 0.7 declares every
output dependent on every input). `test.nan_at` makes the aileron NaN
from that time on, to test that the master blames this FMU.
"""
from pythonfmu import DefaultExperiment, Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class PyController(Fmi2Slave):
    author = "ocean-kite tests"
    description = "roll damper: aileron = -gain * roll rate"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=600.0, step_size=0.01)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.p = 0.0
        self.gain = 0.05
        self.nan_at = -1.0
        self.register_variable(Real("kite.p", causality=Fmi2Causality.input,
                                    getter=lambda: self.p, setter=self.set_p))
        self.register_variable(Real("roll.gain", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable,
                                    getter=lambda: self.gain, setter=self.set_gain))
        self.register_variable(Real("test.nan_at", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable,
                                    getter=lambda: self.nan_at, setter=self.set_nan_at))
        self.register_variable(Real("ctrl.aileron", causality=Fmi2Causality.output,
                                    getter=self.aileron))
        for name in ["ctrl.elevator", "ctrl.rudder", "ctrl.winch_speed"]:
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        getter=lambda: 0.0))

    def set_p(self, v):
        self.p = v

    def set_gain(self, v):
        self.gain = v

    def set_nan_at(self, v):
        self.nan_at = v

    def aileron(self):
        if 0.0 <= self.nan_at <= self.time:
            return float("nan")
        return -self.gain * self.p

    def do_step(self, current_time, step_size):
        self.time = current_time + step_size
        return True
