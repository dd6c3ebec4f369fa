dva clear
dva add b1 node 1 mass 1kg freq 9Hz
dva add b2 node 99 mass 1kg freq 9Hz
