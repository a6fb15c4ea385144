# The Coin3D viewer library (hanim_viewer) is added with the viewer issue.
