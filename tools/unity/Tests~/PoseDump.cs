// The C# receiver outside Unity, for tests: listens for the twin's pose stream for a while and
// writes one line per pose it decoded, every float as its 64 bits in hex, so the Rust side can
// check each one bit for bit (tests/tests/live_viewers.rs). With --self-test, checks the
// receiver's interpolation on made-up poses instead and exits 1 on a failure.
//
//   mono PoseDump.exe ADDRESS PORT SECONDS OUT.txt
//   mono PoseDump.exe --self-test
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using System.Threading;
using Twinsync;

static class PoseDump
{
    static string Bits(double[] q)
    {
        if (q == null) return "-";
        var parts = new string[q.Length];
        for (int j = 0; j < q.Length; j++) parts[j] = BitConverter.DoubleToInt64Bits(q[j]).ToString("x16");
        return string.Join(",", parts);
    }

    static int SelfTest()
    {
        var list = new List<Arrival>();
        for (int k = 0; k < 3; k++)
        {
            var q = new double[Pose.Joints];
            for (int j = 0; j < Pose.Joints; j++) q[j] = k * 0.1 + j;
            list.Add(new Arrival { Pose = new Pose { Slot = (ulong)(10 * k), Shown = q, Ghost = k == 1 ? q : null }, ReceivedMs = 10.0 * k });
        }
        double[] s = new double[7], g = new double[7];
        bool hasGhost;
        var failures = new List<string>();
        if (!PoseReceiver.Interpolate(list, 15.0, s, g, out hasGhost)) failures.Add("no pose at t = 15");
        if (Math.Abs(s[3] - (0.15 + 3)) > 1e-12) failures.Add("t = 15 is not half-way between the poses at 10 and 20: " + s[3]);
        if (!hasGhost || g[0] != 0.1) failures.Add("the ghost at t = 15 is not the newest at or before it");
        PoseReceiver.Interpolate(list, 99.0, s, g, out hasGhost);
        if (s[0] != 0.2) failures.Add("after the newest pose it holds the newest: " + s[0]);
        PoseReceiver.Interpolate(list, -5.0, s, g, out hasGhost);
        if (s[0] != 0.0) failures.Add("before the oldest pose it holds the oldest: " + s[0]);
        if (Pose.Decode(new byte[160], 160) != null) failures.Add("zeros decoded as a pose");
        if (Pose.Decode(new byte[10], 10) != null) failures.Add("a short datagram decoded as a pose");
        foreach (var f in failures) Console.Error.WriteLine("self-test: " + f);
        Console.WriteLine(failures.Count == 0 ? "self-test: ok" : "self-test: FAILED");
        return failures.Count == 0 ? 0 : 1;
    }

    static int Main(string[] args)
    {
        if (args.Length == 1 && args[0] == "--self-test") return SelfTest();
        if (args.Length != 4)
        {
            Console.Error.WriteLine("usage: mono PoseDump.exe ADDRESS PORT SECONDS OUT.txt | --self-test");
            return 2;
        }
        int port = int.Parse(args[1], CultureInfo.InvariantCulture);
        double seconds = double.Parse(args[2], CultureInfo.InvariantCulture);
        var lines = new List<string>();
        using (var r = new PoseReceiver(port, args[0]))
        {
            r.OnPose = (p, raw) =>
            {
                var line = string.Format(CultureInfo.InvariantCulture, "{0:x16} {1} {2} {3} {4} {5} {6}",
                    p.SessionId, p.Slot, p.TwinTimeNs, Bits(p.Shown), p.Ghost == null ? "-" : p.GhostSlot.ToString(CultureInfo.InvariantCulture),
                    Bits(p.Ghost), p.SamplesAccepted);
                lock (lines) lines.Add(line);
            };
            r.Start();
            Console.WriteLine("listening on " + args[0] + ":" + r.Port);
            Thread.Sleep(TimeSpan.FromSeconds(seconds));
            ulong last;
            var ids = r.Sessions(out last);
            double age;
            var state = ids.Length > 0 ? r.State(last, 250, out age) : StreamState.NoStream;
            lock (lines)
            {
                lines.Add(string.Format(CultureInfo.InvariantCulture, "summary received={0} malformed={1} sessions={2} state={3}",
                    r.Received, r.Malformed, ids.Length, state));
                File.WriteAllLines(args[3], lines.ToArray(), new UTF8Encoding(false));
            }
        }
        return 0;
    }
}
