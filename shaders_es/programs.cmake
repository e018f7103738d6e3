# SPDX-License-Identifier: MIT
# The shader manifest: program name -> vertex and fragment sources (paths relative to here).
loamap_shader_program(NAME mesh VERT mesh.vert FRAG mesh.frag)
