"""Dynamics of articulated robots by recursion over their kinematic tree (derive/spec.py,
KinematicTree): the joint transforms (kinematics.py), the composite-rigid-body algorithm for M
and the recursive Newton-Euler algorithm for the velocity and gravity terms (dynamics.py),
every intermediate a named definition (Featherstone, Rigid Body Dynamics Algorithms, 2008,
chs. 5-6; SymPyBotics' rne.py keeps its intermediates the same way). Cost: O(n) definitions
per recursion and O(n d) for M (d the tree's depth), never an expanded closed form."""
