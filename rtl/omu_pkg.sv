// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pkg: types and constants shared by the whole accelerator.
//
// Node word (64 bits, one per bank entry), the OMU paper's format:
//   [63:32] ptr    row that holds this node's 8 children (child i in bank i)
//   [31:16] tags   2 bits per child, child i at bits 2i+1:2i, OctoMap .bt encoding:
//                  00 unknown (absent), 01 free leaf, 10 occupied leaf, 11 inner node
//   [15:0]  lo     log-odds, signed fixed point with LogOddsFrac fractional bits
//
// Log-odds format: signed 16 bit, 12 fractional bits (s3.12, range [-8, 8), step 2^-12).
// Why: OctoMap's defaults live in [-2.0, 3.51]; 3 integer bits leave room for clamps up to
// p = 0.9996 while 12 fractional bits keep the quantisation of hit (+0.847298) and miss
// (-0.405465) below 1.2e-4. Sums of multiples of 2^-12 below 8 are exact in float32 too, so
// OctoMap run with the quantised parameters reproduces this datapath bit for bit; see
// docs/pe.md for the measured agreement with OctoMap's float defaults.
package omu_pkg;

  localparam int unsigned TreeDepth   = 16;  // OctoMap tree depth
  localparam int unsigned KeyW        = 16;  // key bits per axis
  // One PE per first-level octant: the key's top bit per axis selects the PE, so the count is
  // fixed by the tree, not a design choice (a different count needs another partition).
  localparam int unsigned NumPes      = 8;
  localparam int unsigned NumBanks    = 8;   // banks per PE = children per node
  localparam int unsigned WordW       = 64;  // node word width
  localparam int unsigned LogOddsW    = 16;
  localparam int unsigned LogOddsFrac = 12;
  localparam int unsigned DepthW      = 5;   // 0..16

  // Child status tags (.bt encoding).
  localparam logic [1:0] TagUnknown  = 2'b00;
  localparam logic [1:0] TagFree     = 2'b01;
  localparam logic [1:0] TagOccupied = 2'b10;
  localparam logic [1:0] TagInner    = 2'b11;

  typedef logic [WordW-1:0]    word_t;
  typedef logic [KeyW-1:0]     key_axis_t;
  typedef logic signed [LogOddsW-1:0] logodds_t;

  typedef struct packed {
    logic [31:0] ptr;
    logic [15:0] tags;
    logodds_t    lo;
  } node_t;

  typedef struct packed {
    key_axis_t z;
    key_axis_t y;
    key_axis_t x;
  } key_t;

  // PE request opcodes.
  localparam logic [1:0] OpUpdate = 2'd0;  // voxel update, hit selects hit/miss log-odds
  localparam logic [1:0] OpQuery  = 2'd1;  // voxel query, answered on the response port
  localparam logic [1:0] OpRead   = 2'd2;  // node-word readback: row = {key.y, key.x}, bank = key.z[2:0]
  localparam logic [1:0] OpClear  = 2'd3;  // clear the map (rows, stack, root); counters kept

  typedef struct packed {
    logic [1:0] op;
    logic       hit;   // OpUpdate: 1 = occupied (hit), 0 = free (miss)
    key_t       key;
  } pe_req_t;

  // PE response (OpQuery and OpRead only; updates and clears have no response).
  typedef struct packed {
    logic [1:0] op;
    logic [1:0] status;  // OpQuery: TagUnknown, TagFree or TagOccupied
    logic [DepthW-1:0] depth;  // OpQuery: depth of the node found (1..16), or of the first
                               // missing node when unknown
    logodds_t   lo;      // OpQuery: log-odds of the node found (0 when unknown)
    word_t      word;    // OpRead: the node word
  } pe_rsp_t;

  // Widths of the request/response structs as plain numbers: Yosys 0.23 rejects $bits() of a
  // type name, and builds unpacked arrays of packed structs one element wide, so modules
  // that keep arrays of them use logic [PeReqW-1:0] arrays. Checked against $bits() in
  // simulation by omu_core.
  localparam int unsigned PeReqW = 2 + 1 + 3 * KeyW;                  // 51
  localparam int unsigned PeRspW = 2 + 2 + DepthW + LogOddsW + WordW;  // 89

  // Host command FIFO entry (omu_cmd_dispatch): a kind and a 96-bit payload whose layout
  // depends on the kind. Payload bits a kind does not use are 0.
  localparam logic [2:0] CmdPoint = 3'd0;  // a point for the ray caster
  localparam logic [2:0] CmdVoxel = 3'd1;  // a direct voxel update
  localparam logic [2:0] CmdQuery = 3'd2;  // a voxel query
  localparam logic [2:0] CmdRead  = 3'd3;  // a node-word readback
  localparam logic [2:0] CmdClear = 3'd4;  // clear the map (no payload)

  typedef struct packed {
    logic [31:0] z;  // float32 bit patterns, metres, world frame
    logic [31:0] y;
    logic [31:0] x;
  } cmd_point_t;

  typedef struct packed {
    logic [46:0] zero;
    logic        hit;  // 1 = occupied (hit), 0 = free (miss)
    key_t        key;
  } cmd_voxel_t;

  typedef struct packed {
    logic [47:0] zero;
    key_t        key;
  } cmd_query_t;

  typedef struct packed {
    logic [57:0] zero;
    logic [2:0]  pe;
    logic [2:0]  bank;
    logic [31:0] row;
  } cmd_read_t;

  typedef union packed {
    cmd_point_t point;
    cmd_voxel_t voxel;
    cmd_query_t query;
    cmd_read_t  read;
  } cmd_payload_t;

  typedef struct packed {
    logic [2:0]   kind;  // Cmd*
    cmd_payload_t payload;
  } cmd_t;

  // $bits(cmd_t) as a plain number, for the FIFO width (see PeReqW); checked by
  // omu_cmd_dispatch.
  localparam int unsigned CmdW = 3 + 96;

  // PE events (omu_pe event_o, logged by omu_pe_tracer in simulation): a prune, an expansion,
  // a created path node, a refused update. At most one per cycle.
  localparam logic [1:0] EvPrune  = 2'd0;
  localparam logic [1:0] EvExpand = 2'd1;
  localparam logic [1:0] EvCreate = 2'd2;
  localparam logic [1:0] EvRefuse = 2'd3;

  typedef struct packed {
    logic              valid;
    logic [1:0]        kind;   // Ev*
    logic [DepthW-1:0] depth;  // depth of the node pruned / expanded / created, or of the walk
    logic [31:0]       row;    // row freed (prune), taken (expand, create), rows needed (refuse)
    logodds_t          value;  // log-odds of the node: after the prune, of the expanded node
                               // (expand); 0 for create and refuse
  } pe_event_t;

endpackage : omu_pkg
