"""Start, stop and inspect the service mesh described by ``deploy/graph.yaml``."""
