# glskin_skin: to be written
