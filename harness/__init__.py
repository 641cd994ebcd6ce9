"""proppant-harness: concentration transport vs MP-PIC for proppant in a fracture slot."""

__version__ = "0.1.0"
