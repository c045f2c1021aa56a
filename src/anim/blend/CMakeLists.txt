# glskin_anim_blend: playback and blending (to be written)
