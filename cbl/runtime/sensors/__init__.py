"""Sensor transforms (eq. 3.2): resources and sensor signals -> a value in a typed domain."""
