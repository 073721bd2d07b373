"""The IK as a data-flow graph: the equations, their evaluation, schedule and bounds."""
