# Benchmarks are added per issue (bench/read_scene, ...).
