#local Size = 0.5;
#declare Thing = box { -Size, Size pigment { rgb <0.9, 0.9, 0.9> } };
