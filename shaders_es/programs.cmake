# SPDX-License-Identifier: MIT
# The shader manifest: program name -> vertex and fragment sources (paths relative to here).
loamap_shader_program(NAME mesh VERT mesh.vert FRAG mesh.frag)
loamap_shader_program(NAME map VERT map.vert FRAG map.frag)
loamap_shader_program(NAME map_ids VERT map.vert FRAG map_ids.frag)
loamap_shader_program(NAME bend_probe VERT bend_probe.vert FRAG bend_probe.frag)
loamap_shader_program(NAME terrain VERT terrain.vert FRAG terrain.frag)
loamap_shader_program(NAME terrain_ids VERT terrain.vert FRAG terrain_ids.frag)
loamap_shader_program(NAME loa_probe VERT loa_probe.vert FRAG bend_probe.frag)
loamap_shader_program(NAME sky VERT sky.vert FRAG sky.frag)
loamap_shader_program(NAME ground VERT ground.vert FRAG ground.frag)
loamap_shader_program(NAME route VERT route.vert FRAG route.frag)
loamap_shader_program(NAME feature_state VERT feature_state.vert FRAG feature_state.frag)
loamap_shader_program(NAME label VERT label.vert FRAG label.frag)
