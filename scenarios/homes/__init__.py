"""Procedural homes: a seeded generator of world files (see GENERATOR.md)."""
