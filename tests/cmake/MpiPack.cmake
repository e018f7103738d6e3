# SPDX-License-Identifier: MIT
# loamap-pack-mpi end to end, run by ctest:
#   cmake -DMPIEXEC=mpirun -DNP=2 -DPACK=loamap-pack -DPACK_MPI=loamap-pack-mpi
#         -DARGS="in.osm.pbf|--dem|x.hgt" -DOUT=dir -DMODE=match|fail [-DREGEX=...]
#         [-DFAIL_RANK=r] [-DOWN_LINES=1] [-DNODE_COUNTER=0] [-DSPLIT_LINES=0]
#         [-DRANK0_OWNS_NONE=1] -P MpiPack.cmake
# match: the pack of NP ranks is byte-identical to loamap-pack's on the same input and options.
#        OWN_LINES: every rank but 0 keeps its own shards' lines and borrows what its windows
#        reach; each must keep fewer than all, and borrow some.
#        NODE_COUNTER=0: no node shares a counter (LOAMAP_SPLIT_NODE_COUNTER=0): every rank is a
#        group of its own, as with one rank per node.
#        SPLIT_LINES=0: every rank keeps every line (LOAMAP_SPLIT_LINES=0); none may borrow one.
#        RANK0_OWNS_NONE: rank 0 owns no shard (rank0ShareOf: enough ranks that its tables
#        outweigh a share); every other rank owns some.
# fail:  the run exits non-zero, prints REGEX, and leaves no pack and no temporary file.
# Root-safe: OpenMPI refuses root unless told (CI runs as root); shared-memory transport
# without single-copy (containers forbid the ptrace it needs); more ranks than cores allowed.
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
set(ENV{OMPI_MCA_btl_vader_single_copy_mechanism} none)
set(ENV{OMPI_MCA_rmaps_base_oversubscribe} 1)
if(DEFINED SPLIT_LINES)
    set(ENV{LOAMAP_SPLIT_LINES} ${SPLIT_LINES})
endif()
if(DEFINED NODE_COUNTER)
    set(ENV{LOAMAP_SPLIT_NODE_COUNTER} ${NODE_COUNTER})
endif()
if(DEFINED FAIL_RANK)
    set(ENV{LOAMAP_MPI_FAIL_RANK} ${FAIL_RANK})
endif()
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(mpi_pack ${OUT}/np${NP}.loapack)
execute_process(COMMAND ${MPIEXEC} -n ${NP} ${PACK_MPI} ${args} -o ${mpi_pack}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(MODE STREQUAL "fail")
    include(${CMAKE_CURRENT_LIST_DIR}/ExpectFailureCheck.cmake)
    expect_failure("${rc}" "${out}${err}" "${REGEX}")
    file(GLOB left ${OUT}/*)
    if(left)
        message(FATAL_ERROR "a failed run left files behind: ${left}")
    endif()
    return()
endif()
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PACK_MPI} on ${NP} ranks failed (${rc})")
endif()
if(OWN_LINES)
    string(REGEX MATCH "lines held per rank \\(kept \\+ most lent at once, of ([0-9]+)\\):([0-9 +]*)"
           held "${err}")
    if(NOT held)
        message(FATAL_ERROR "no line of lines held per rank")
    endif()
    set(total ${CMAKE_MATCH_1})
    string(REGEX MATCHALL "[0-9]+ \\+ [0-9]+" per_rank "${CMAKE_MATCH_2}")
    list(REMOVE_AT per_rank 0) # rank 0 keeps every line
    foreach(entry ${per_rank})
        string(REGEX MATCH "([0-9]+) \\+ ([0-9]+)" parts "${entry}")
        if(NOT CMAKE_MATCH_1 LESS total OR CMAKE_MATCH_2 EQUAL 0)
            message(FATAL_ERROR "a rank other than 0 kept ${CMAKE_MATCH_1} of ${total} lines and "
                                "borrowed ${CMAKE_MATCH_2}: expected fewer than all, and some")
        endif()
    endforeach()
endif()
if(DEFINED SPLIT_LINES AND NOT SPLIT_LINES)
    if(NOT "${err}" MATCHES "lines held per rank \\(kept \\+ most lent at once, of ([0-9]+)\\):")
        message(FATAL_ERROR "no line of lines held per rank")
    endif()
    string(REPEAT " ${CMAKE_MATCH_1} \\+ 0" ${NP} all_kept)
    if(NOT "${err}" MATCHES "of ${CMAKE_MATCH_1}\\):${all_kept}\n")
        message(FATAL_ERROR "LOAMAP_SPLIT_LINES=0: a rank did not keep every line")
    endif()
endif()
if(RANK0_OWNS_NONE)
    string(REGEX MATCH "footprints held per rank \\(own \\+ lent, of [0-9]+\\):([0-9 +]*)" held
           "${err}")
    if(NOT held)
        message(FATAL_ERROR "no line of footprints held per rank")
    endif()
    string(REGEX MATCHALL "[0-9]+ \\+ [0-9]+" per_rank "${CMAKE_MATCH_1}")
    list(LENGTH per_rank ranks)
    if(NOT ranks EQUAL NP)
        message(FATAL_ERROR "footprints held: ${ranks} ranks listed, expected ${NP}")
    endif()
    foreach(entry ${per_rank})
        string(REGEX MATCH "([0-9]+) \\+" parts "${entry}")
        list(APPEND owned ${CMAKE_MATCH_1})
    endforeach()
    list(POP_FRONT owned owned0)
    if(NOT owned0 EQUAL 0)
        message(FATAL_ERROR "rank 0 owns ${owned0} buildings: expected none on ${NP} ranks")
    endif()
    foreach(n ${owned})
        if(n EQUAL 0)
            message(FATAL_ERROR "a rank other than 0 owns no building: ${per_rank}")
        endif()
    endforeach()
endif()
set(one_pack ${OUT}/one.loapack)
execute_process(COMMAND ${PACK} ${args} -o ${one_pack} --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PACK} failed (${rc}): ${err}")
endif()
file(SIZE ${one_pack} one_size)
file(SIZE ${mpi_pack} mpi_size)
file(SHA256 ${one_pack} one_hash)
file(SHA256 ${mpi_pack} mpi_hash)
message("loamap-pack: ${one_size} B ${one_hash}\n${NP} ranks:    ${mpi_size} B ${mpi_hash}")
if(NOT one_hash STREQUAL mpi_hash)
    message(FATAL_ERROR "the pack of ${NP} ranks differs from loamap-pack's")
endif()
