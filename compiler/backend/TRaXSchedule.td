//===-- TRaXSchedule.td - TRaX scheduling model ------------*- tablegen -*-===//
//
// In-order, single issue per thread. One processor resource per functional unit, with
// the unit's latency from docs/isa.csv (TRaX's default configuration: FP add and multiply
// 2 cycles, reciprocal / inverse square root / divide 16, integer 1), so the machine
// scheduler separates long-latency results from their uses.
//
//===----------------------------------------------------------------------===//

def TRaXModel : SchedMachineModel {
  let IssueWidth = 1;
  let MicroOpBufferSize = 0; // in order
  let LoadLatency = 1;
  let MispredictPenalty = 1;
  let CompleteModel = 0;
  let PostRAScheduler = 1;
}

let SchedModel = TRaXModel in {
  foreach W = TRaXUnitWrites in {
    def TRaXUnit#W.Unit : ProcResource<1>;
    def : WriteRes<W, [!cast<ProcResource>("TRaXUnit"#W.Unit)]> {
      let Latency = W.UnitLatency;
    }
  }
}
