// Receives the twin's pose stream on a background thread and keeps, per session, the recent
// poses with their local arrival times, so the main thread can ask for the pose to draw now
// (interpolated between the two poses around "now minus the play-out delay") and for the
// stream's state. Plain C#, no UnityEngine.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Net;
using System.Net.Sockets;
using System.Threading;

namespace Twinsync
{
    public enum StreamState { NoStream, Live, Stale }

    /// <summary>A pose with the local time it arrived, ms (a monotonic clock).</summary>
    public struct Arrival
    {
        public Pose Pose;
        public double ReceivedMs;
    }

    public sealed class PoseReceiver : IDisposable
    {
        /// <summary>Poses kept per session for interpolation (about 0.3 s at 100 Hz).</summary>
        public const int Kept = 32;

        readonly UdpClient socket;
        readonly Thread thread;
        readonly object gate = new object();
        readonly Dictionary<ulong, List<Arrival>> sessions = new Dictionary<ulong, List<Arrival>>();
        readonly Stopwatch clock = Stopwatch.StartNew();
        volatile bool running = true;
        ulong newest;
        long received, malformed;

        /// <summary>Called on the receive thread for every pose (tests, logging).</summary>
        public Action<Pose, byte[]> OnPose;

        /// <summary>Listens on address:port (loopback by default: the stream is not encrypted).</summary>
        public PoseReceiver(int port, string address = "127.0.0.1")
        {
            socket = new UdpClient(new IPEndPoint(IPAddress.Parse(address), port));
            socket.Client.ReceiveTimeout = 200;
            socket.Client.ReceiveBufferSize = 1 << 20;
            thread = new Thread(Run) { IsBackground = true, Name = "twinsync-poses" };
        }

        public int Port { get { return ((IPEndPoint)socket.Client.LocalEndPoint).Port; } }
        public long Received { get { return Interlocked.Read(ref received); } }
        public long Malformed { get { return Interlocked.Read(ref malformed); } }
        public double NowMs { get { return clock.Elapsed.TotalMilliseconds; } }

        public void Start() { thread.Start(); }

        void Run()
        {
            var from = new IPEndPoint(IPAddress.Any, 0);
            while (running)
            {
                byte[] d;
                try { d = socket.Receive(ref from); }
                catch (SocketException) { continue; } // the time-out: look at `running` again
                catch (ObjectDisposedException) { return; }
                var p = Pose.Decode(d, d.Length);
                if (p == null) { Interlocked.Increment(ref malformed); continue; }
                Interlocked.Increment(ref received);
                var a = new Arrival { Pose = p, ReceivedMs = NowMs };
                lock (gate)
                {
                    List<Arrival> list;
                    if (!sessions.TryGetValue(p.SessionId, out list))
                    {
                        list = new List<Arrival>(Kept + 1);
                        sessions[p.SessionId] = list;
                    }
                    if (list.Count > 0 && p.Slot < list[list.Count - 1].Pose.Slot) list.Clear(); // a new session of the device
                    list.Add(a);
                    if (list.Count > Kept) list.RemoveAt(0);
                    newest = p.SessionId;
                }
                var cb = OnPose;
                if (cb != null) cb(p, d);
            }
        }

        /// <summary>The sessions heard from, and the one heard from last.</summary>
        public ulong[] Sessions(out ulong last)
        {
            lock (gate)
            {
                last = newest;
                var ids = new ulong[sessions.Count];
                sessions.Keys.CopyTo(ids, 0);
                Array.Sort(ids);
                return ids;
            }
        }

        /// <summary>The stream's state for a session: stale when its last pose is older than staleMs.</summary>
        public StreamState State(ulong session, double staleMs, out double ageMs)
        {
            lock (gate)
            {
                List<Arrival> list;
                if (!sessions.TryGetValue(session, out list) || list.Count == 0) { ageMs = double.PositiveInfinity; return StreamState.NoStream; }
                ageMs = NowMs - list[list.Count - 1].ReceivedMs;
                return ageMs > staleMs ? StreamState.Stale : StreamState.Live;
            }
        }

        /// <summary>The pose to draw now: the shown angles at local time now - delayMs, interpolated.</summary>
        public bool Sample(ulong session, double delayMs, double[] shown, double[] ghost, out bool hasGhost)
        {
            hasGhost = false;
            lock (gate)
            {
                List<Arrival> list;
                if (!sessions.TryGetValue(session, out list)) return false;
                return Interpolate(list, NowMs - delayMs, shown, ghost, out hasGhost);
            }
        }

        /// <summary>
        /// The shown angles at local time t between the two poses around it (the oldest before the
        /// first, the newest after the last); the ghost is the newest one at or before t.
        /// </summary>
        public static bool Interpolate(List<Arrival> list, double t, double[] shown, double[] ghost, out bool hasGhost)
        {
            hasGhost = false;
            int before = -1, after = -1;
            for (int i = 0; i < list.Count; i++)
            {
                if (list[i].Pose.Shown == null) continue;
                if (list[i].ReceivedMs <= t) before = i;
                else { after = i; break; }
            }
            if (before < 0 && after < 0) return false;
            if (before < 0 || after < 0)
            {
                Array.Copy(list[before >= 0 ? before : after].Pose.Shown, shown, Pose.Joints);
            }
            else
            {
                Arrival a = list[before], b = list[after];
                double f = (t - a.ReceivedMs) / Math.Max(b.ReceivedMs - a.ReceivedMs, 1e-9);
                for (int j = 0; j < Pose.Joints; j++) shown[j] = a.Pose.Shown[j] + f * (b.Pose.Shown[j] - a.Pose.Shown[j]);
            }
            for (int i = list.Count - 1; i >= 0; i--)
            {
                if (list[i].Pose.Ghost != null && (list[i].ReceivedMs <= t || i == 0))
                {
                    Array.Copy(list[i].Pose.Ghost, ghost, Pose.Joints);
                    hasGhost = true;
                    break;
                }
            }
            return true;
        }

        public void Dispose()
        {
            running = false;
            socket.Close();
            if (thread.IsAlive) thread.Join(1000);
        }
    }
}
