# syn_erosion.py - the manual's scene (chapter 5, "同构造剥蚀"), transcribed by hand as a clean VBOX 1.4 script:
# the PDF's line wraps, glued keywords and page-break marks are repaired. Check it with
#   vboxc --check examples/syn_erosion.py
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
# 设置墙的挤压量 x 方向推进 1000.0, 每挤压 1000.0 保存一次计算结果
IMPLE wall id 1 xmove 1000.0 save 1000.0 print 1000.0 ps 1000.0

##### 剥蚀 #####
# 删除 4000 米以上的颗粒
DEL RANGE y 4000.0 999000.0
#####

# 设置墙的挤压速度 x 方向速度为 2.0
WALL id 1 xv 2.0
# 设置墙的挤压量 x 方向推进 5000.0, 每挤压 2000.0 保存一次计算结果
IMPLE wall id 1 xmove 5000.0 save 2000.0 print 1000.0 ps 1000.0

# 计算停止
STOP
