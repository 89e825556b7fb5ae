// The twin endpoint's pose stream (bridge::viewer in the Rust code): one UDP datagram per session
// per pose, little-endian, 160 bytes. Plain C#, no UnityEngine: compiled and tested with mono.
//
// offset size field
//      0    4 magic "TSPV"
//      4    1 version (1)
//      5    1 flags: bit 0 the shown pose is valid, bit 1 the ghost is valid
//      6    2 reserved, 0
//      8    8 session id
//     16    8 slot of the shown pose (the device's slot now, 1 ms each)
//     24    8 twin clock when sent, ns
//     32   56 shown joint angles q1..q7, rad, f64
//     88    8 slot of the ghost (the newest reading received)
//     96   56 ghost joint angles q1..q7, rad, f64
//    152    8 samples accepted in the session so far
using System;

namespace Twinsync
{
    /// <summary>One pose of one session, as the twin streamed it.</summary>
    public sealed class Pose
    {
        public const int Length = 160;
        public const int Joints = 7;

        public ulong SessionId;
        public ulong Slot;
        public ulong TwinTimeNs;
        /// <summary>What the twin shows (its prediction of the arm now), rad; null before its first close.</summary>
        public double[] Shown;
        /// <summary>The newest reading received (the true arm, one delay ago), rad; null if none.</summary>
        public double[] Ghost;
        public ulong GhostSlot;
        public ulong SamplesAccepted;

        static ulong U64(byte[] d, int at)
        {
            ulong v = 0;
            for (int i = 7; i >= 0; i--) v = (v << 8) | d[at + i];
            return v;
        }

        static double F64(byte[] d, int at)
        {
            return BitConverter.Int64BitsToDouble(unchecked((long)U64(d, at)));
        }

        static double[] Angles(byte[] d, int at)
        {
            var q = new double[Joints];
            for (int j = 0; j < Joints; j++) q[j] = F64(d, at + 8 * j);
            return q;
        }

        /// <summary>Parses one datagram; null if it is not a pose of this version.</summary>
        public static Pose Decode(byte[] d, int length)
        {
            if (d == null || length != Length || d.Length < Length) return null;
            if (d[0] != (byte)'T' || d[1] != (byte)'S' || d[2] != (byte)'P' || d[3] != (byte)'V' || d[4] != 1) return null;
            byte flags = d[5];
            var p = new Pose
            {
                SessionId = U64(d, 8),
                Slot = U64(d, 16),
                TwinTimeNs = U64(d, 24),
                GhostSlot = U64(d, 88),
                SamplesAccepted = U64(d, 152),
            };
            if ((flags & 1) != 0) p.Shown = Angles(d, 32);
            if ((flags & 2) != 0) p.Ghost = Angles(d, 96);
            else p.GhostSlot = 0;
            return p;
        }
    }
}
