# glskin_anim: to be written
