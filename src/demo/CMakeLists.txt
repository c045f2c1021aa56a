# glskin_demo: the lecture's demo pictures (to be written)
