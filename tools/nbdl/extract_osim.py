#!/usr/bin/env python3
"""Write tools/nbdl/geometry.py from the OpenSim head-neck model file.

    python3 tools/nbdl/extract_osim.py Mortensen2014_rigidTorso.osim > tools/nbdl/geometry.py

The file is models/Mortensen2014_rigidTorso.osim of github.com/mjhmilla/kinematicPassengerModel
(commit 5096f55); what is taken and how is in the docstring written at the top of the output.
Standard library only.
"""
import math
import sys
import xml.etree.ElementTree as ET

HEADER = '''"""Geometry, masses and muscle paths of the head-neck model, in hsm's axes.

Taken from the OpenSim head-neck model of Vasavada, Li and Delp (1998, Spine 23:412-422),
as extended by Mortensen, Vasavada and Merryweather (2018, PLoS One 13:e0199912), in the
file models/Mortensen2014_rigidTorso.osim of github.com/mjhmilla/kinematicPassengerModel
(commit 5096f55). tools/nbdl/extract_osim.py wrote this file from that model: the joint
centres, the mass centres and the muscle path points, composed through the model's
joint frames at its default (neutral) pose, turned from OpenSim's axes (x forward, y up,
z right) into hsm's (x forward, y left, z up), moved so that the T1-C7 joint centre is
the origin, and divided by the file's uniform scale factor 0.891215 (its bone meshes and
joint offsets are the generic model scaled by it), which brings back the generic model:
a 50th percentile adult male. Body ids: C1..C7 = 1..7, T1 = 8, head = 10; the model's
torso, rib cage, clavicles and scapulae move with T1 here (id 8). The hyoid and jaw
muscles are left out (the 2014 file hangs them on C1 and C3, without a hyoid).
Units: m, kg, N.
"""
'''
if len(sys.argv) != 2:
    sys.exit("usage: extract_osim.py MODEL.osim > tools/nbdl/geometry.py")
r = ET.parse(sys.argv[1]).getroot()
m = r.find('Model')
print(HEADER)
S=1/0.89121499341029486
def rot(o):
    a,b,c=o
    def Rx(t): return [[1,0,0],[0,math.cos(t),-math.sin(t)],[0,math.sin(t),math.cos(t)]]
    def Ry(t): return [[math.cos(t),0,math.sin(t)],[0,1,0],[-math.sin(t),0,math.cos(t)]]
    def Rz(t): return [[math.cos(t),-math.sin(t),0],[math.sin(t),math.cos(t),0],[0,0,1]]
    def mm(A,B): return [[sum(A[i][k]*B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mm(mm(Rx(a),Ry(b)),Rz(c))
def app(R,p): return [sum(R[i][k]*p[k] for k in range(3)) for i in range(3)]
bodies={}
for b in m.iter('Body'):
    bodies[b.get('name')]=dict(mass=float(b.find('mass').text), com=[float(x) for x in b.find('mass_center').text.split()])
# body placement: (origin, R) in spine frame
place={'spine':([0,0,0],rot([0,0,0]))}
joints={}
for j in m.find('JointSet').find('objects'):
    pf=j.find('socket_parent_frame').text; cf=j.find('socket_child_frame').text
    fr={}
    for f in j.find('frames'):
        fr[f.get('name')]=(f.find('socket_parent').text.split('/')[-1],[float(x) for x in f.find('translation').text.split()],[float(x) for x in f.find('orientation').text.split()])
    (pb,pt,po),(cb,ct,co)=fr[pf],fr[cf]
    if pb=='ground': continue
    assert co==[0,0,0]
    O,R=place[pb]
    jc=[O[i]+app(R,pt)[i] for i in range(3)]
    Rj=rot(po)
    # child origin = jc - Rchild*ct, Rchild = R*Rj
    def mm(A,B): return [[sum(A[i][k]*B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    Rc=mm(R,Rj)
    oc=[jc[i]-app(Rc,ct)[i] for i in range(3)]
    place[cb]=(oc,Rc)
    joints[j.get('name')]=(pb,cb,jc)
def G(body,p):
    O,R=place[body]; q=[O[i]+app(R,p)[i] for i in range(3)]
    return q
J1=joints['auxt1jnt'][2]
def H(q):  # osim spine frame -> hsm (x fwd, y left, z up), relative to J1, unscaled
    return (round(S*(q[0]-J1[0]),5), round(-S*(q[2]-J1[2]),5), round(S*(q[1]-J1[1]),5))
names={'spine':8,'ribcage':8,'rclavicle':8,'lclavicle':8,'rscapula':8,'lscapula':8,'cerv7':7,'cerv6':6,'cerv5':5,'cerv4':4,'cerv3':3,'cerv2':2,'cerv1':1,'skull':10}
print("JOINTS = [  # (lower body, upper body, centre (x, y, z) m)")
for jn in ['auxt1jnt','aux7jnt','aux6jnt','aux5jnt','aux4jnt','aux3jnt','aux2jnt','aux1jnt']:
    pb,cb,jc=joints[jn]; print(f"    ({names[pb]}, {names[cb]}, {H(jc)}),  # {jn}")
print("]")
print("BODY_CG = {  # body id: (osim mass kg, CG (x, y, z) m)")
for b in ['cerv7','cerv6','cerv5','cerv4','cerv3','cerv2','cerv1','skull']:
    print(f"    {names[b]}: ({bodies[b]['mass']:.4f}, {H(G(b,bodies[b]['com']))}),  # {b}")
print("}")
hy=('digastric','Genio','Mylo','Stylo','Sterno_hyoid','SternoThyroid','Omo_hyoid')
print("MUSCLES = [  # (name, Fmax N, [(body id, (x, y, z) m), ...] along the path)")
for f in m.find('ForceSet').find('objects'):
    if f.tag!='Millard2012EquilibriumMuscle': continue
    n=f.get('name')
    if n.startswith(hy): continue
    pts=[]
    for pp in f.find('GeometryPath').find('PathPointSet').find('objects'):
        body=pp.find('socket_parent_frame').text.split('/')[-1]
        loc=[float(x) for x in pp.find('location').text.split()]
        pts.append((names[body],H(G(body,loc))))
    print(f"    ('{n}', {float(f.find('max_isometric_force').text):.3f}, {pts}),")
print("]")
