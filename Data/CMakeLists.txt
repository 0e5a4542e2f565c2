# generated meshes (filled below)
