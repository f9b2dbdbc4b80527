# Each axis's discrete control loop analysed exactly (Bode, margins, K_v), its
# response measured on the simulator, relay autotune. docs/tuning.md.
