"""``fetch-robot``: one command for the mesh, a fetch, the experiment, replay and export."""
