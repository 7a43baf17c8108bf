<?xml version="1.0"?>
<!-- A planar two-link arm (l1 = 0.5 m, l2 = 0.4 m, z axes) for tests: closed-