# glskin_anim_path: path animation (to be written)
