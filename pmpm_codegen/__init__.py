"""pmpm-codegen: adaptive robust controller generator for a pneumatic-muscle parallel manipulator."""

__version__ = "0.1.0"
