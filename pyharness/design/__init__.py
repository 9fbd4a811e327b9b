"""Controller design routines (root-locus PD design of Appendix B)."""

from .pd_rootlocus import PDDesign, design_pd, motor_transfer_function

__all__ = ["PDDesign", "design_pd", "motor_transfer_function"]
