# susano_renderings: off-screen OSMesa renderer (filled by issue 5).
