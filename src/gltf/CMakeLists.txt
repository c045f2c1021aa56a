# glskin_gltf: to be written
