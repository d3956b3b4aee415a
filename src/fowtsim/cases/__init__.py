"""The paper's studies and (later) the case schema and runners."""
