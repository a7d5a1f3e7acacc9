"""Finite elements, one per module (scikit-fem style): pure functions of the initial
coordinates X (ne, 4), the element dofs and the parameters, vectorised over elements."""
