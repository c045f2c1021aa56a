# glskin_anim_ik: inverse kinematics (to be written)
