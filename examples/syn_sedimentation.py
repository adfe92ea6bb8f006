# syn_sedimentation.py - the manual's scene (chapter 5, "同构造沉积"; the manual names the file syn_sedimentaion.py), transcribed by hand as a clean VBOX 1.4 script:
# the PDF's line wraps, glued keywords and page-break marks are repaired. Check it with
#   vboxc --check examples/syn_sedimentation.py
# It resumes from 0000046000.sav, the checkpoint push.py writes at step 46000. The file of
# that name is a small real one (55 settled particles of push.py's material, walls 0-2) made
# by our runtime: `make_checkpoint examples/0000046000.sav` (tests/unit/frontend/MakeCheckpoint.cpp).
#####
# title: 同构造沉积
# date: 2019-01-19
# authors: 李长圣
# E-mail: sheng0619@163.com
# more info, see www.geovbox.com
#####
# 从 0000046000.sav < 版本 1.3> 计算节点恢复, 由 一个实例学会 VBOX 生成
RES 0000046000.sav
# 每次 100 步更新一次进度条
SET stepbar 100
# 设置墙的挤压速度 x 方向速度为 2.0
WALL id 1 xv 2.0
# 设置墙的挤压量 x 方向推进 1000.0, 每挤压 2000.0 保存一次计算结果
IMPLE wall id 1 xmove 1000.0 save 2000.0 print 1000.0 ps 1000.0

##### 沉积 #####
# 停止挤压, 墙的 x 方向速度改为 0.0
WALL id 1 xv 0.0
# 沉积. 在挤压前端 12000~40000.0 上方, 沉积约 1 km 颗粒. y 的范围需要设置为 4000~6000.0。
# 经验: 颗粒充填满 2km 范围, 沉积之后的地层厚度约为 1km
GEN NUM 100000.0 rad discrete 60.0 80.0, x ( 12000.0, 40000.0), y ( 4000.0, 6000.0), COLOR red GROUP sed

# 设置沉积颗粒 GROUP=sed 的微观参数
PROP DENSITY 2.5e3, fric 0.3, shear 2.9e9, poiss 0.2, damp 0.4, hertz range GROUP sed
# 计算 2000 步, 让颗粒沉积下来
SET print 100 # 每 100 步输出一次计算结果
CYC 2000
#####

# 设置墙的挤压速度 x 方向速度为 2.0
WALL id 1 xv 2.0
# 设置墙的挤压量 x 方向推进 5000.0, 每挤压 2000.0 保存一次计算结果
IMPLE wall id 1 xmove 5000.0 save 2000.0 print 1000.0 ps 1000.0

# 计算停止
STOP
