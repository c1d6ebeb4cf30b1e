"""powergraph: a virtual iron bird."""
