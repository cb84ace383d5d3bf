"""Homes beyond the paper's: hand-written world files and a floor-plan picture command
(README.md), and a seeded procedural generator of homes (GENERATOR.md)."""
