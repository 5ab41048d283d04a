"""PyBullet simulation of Dexter: world, joint servo, load cells, cameras, ground truth."""
