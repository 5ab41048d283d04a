"""Vision sensors of section 7.1.1, registered so the vocabulary check passes and refused at
plan time until ``cbl.vision`` implements them (issue 6). A vision sensor is any
:class:`cbl.runtime.sensors.base.Sensor`: replace these classes in the registry."""

from __future__ import annotations

from cbl.runtime.sensors.base import NotYetImplemented

_ISSUE = "issue 6, cbl.vision"


def _stub(sensor_name: str, resource_kinds=("camera",)) -> type:
    return type(f"Vision_{sensor_name}", (NotYetImplemented,),
                {"name": sensor_name, "kinds": frozenset(resource_kinds), "issue": _ISSUE,
                 "__doc__": f"{sensor_name}: not implemented yet ({_ISSUE})."})


VISION_SENSORS = tuple(_stub(n) for n in ("sigma_cent2", "sigma_maj2", "sigma_min2", "sigma_cent3",
                                          "sigma_maj3", "sigma_min3", "sigma_ecc", "sigma_phi",
                                          "sigma_len"))
