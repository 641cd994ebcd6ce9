"""A case: its parameters (the registry), the methods, and rendering it into OpenFOAM cases.

Kept free of imports: `python3 -m harness.case.codegen` runs at build time with the
standard library alone.
"""
