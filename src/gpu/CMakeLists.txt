# glskin_gpu: to be written
