# glskin_image: to be written
