"""The paper's two cores (Fig. 9 and the arithmetic core) and the one fixed-point format."""
