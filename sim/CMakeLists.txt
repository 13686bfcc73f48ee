# susano_sim: the world (filled by issue 3 and 4).
