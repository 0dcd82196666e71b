"""Closed-loop simulation of the rig with the generated C controller in the loop."""
