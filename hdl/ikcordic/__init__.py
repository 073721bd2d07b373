"""ikcordic: a CORDIC-based inverse-kinematics co-processor generator for a 6-DOF arm."""

__version__ = "0.1.0"
