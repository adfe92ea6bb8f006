# pre_struct.py - the manual's scene (chapter 5, "先存断层设置"), transcribed by hand as a clean VBOX 1.4 script:
# the PDF's line wraps, glued keywords and page-break marks are repaired. Check it with
#   vboxc --check examples/pre_struct.py
# Its EXP writes init_xyr.dat, the settled pack that detachment.py and palaeohigh.py LOAD.
#####
# title: 断层设置方法
# date: 2019-01-20
# authors: 李长圣
# E-mail: sheng0619@163.com
# more info, see www.geovbox.com
#####
# 程序初始化
START
# 关闭圆盘, 颗粒设为球, 计算颗粒体积用  $4/3 \times \pi \times r^3$  计算
set disk off
# 设置研究范围
BOX left 0.0 right 41000.0 bottom 0.0 height 11000.0 kn=0e10 ks=0e10 fric 0.00
# 设置挡板墙, 这里模型采用 hertz 接触模型, 挡板墙的 kn ks 无效, 计算时取颗粒的参数
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 40000.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR black
WALL ID 1, NODES ( 10.0 , 10000.0 ) ( 10.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR blue
WALL ID 2, NODES ( 40000.0 , 10.0 ) ( 40000.0 , 10000.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR red
# 在矩形范围内生成颗粒
GEN NUM 100000.0 rad discrete 60.0 80.0, x ( 10.0, 40000.0 ), y ( 10.0, 10000.0 ), COLOR black GROUP ball_rand
# 设置颗粒的微观参数
PROP DENSITY 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz

# 设置时间步及重力加速度
SET DT 5e-2, GRAVITY 0.0, -9.8
# 设置每 1000 步保存一次 dat 格式的计算结果
SET print 1000
# 沉积, 计算 5000 步
CYC 5000
# 删除 4000 米以上的颗粒
DEL RANGE y 4000.0 999000.0
# 平衡, 计算 1000 步
CYC 1000
# 输出包含颗粒的 [x y r] 信息的初始模型 init_xyr.dat
EXP init_xyr.dat

# 设置 bond 粘结, 使颗粒具有粘聚力
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3
# 给地层赋上颜色
PROP COLOR lg          range y 0.0 500.0
PROP COLOR green       range y 500.0 1000.0
PROP COLOR yellow      range y 1000.0 1500.0
PROP COLOR white       range y 1500.0 2000.0
PROP COLOR black       range y 2000.0 2500.0
PROP COLOR mg          range y 2500.0 3000.0
PROP COLOR blue        range y 3000.0 3500.0
PROP COLOR gb          range y 3500.0 4000.0
PROP COLOR violet      range y 4000.0 4500.0

##### 断层设置 #####
# 用 range P4 (point1) (point2) (point3) (point4) 命令, 逆时针指定四个点
# 四个点组成的多边形, 设置为组 struct1
PROP GROUP struct1 RANGE P4 (4000.0, 0.0) (4500.0, 0.0) (10500.0 4000.0) (10000.0 4000.0)
# 打断 struct1 组内的颗粒粘结
BOND break RANGE GROUP struct1
# 将 struct1 组的颗粒颜色设置为红色, 摩擦系数设置为 0.0, 摩擦系数可以根据断层强弱改变
PROP COLOR red FRIC 0.0 RANGE GROUP struct1
#####

# 设置挡板墙摩擦系数
WALL id 0 fric 0.3
WALL id 1 fric 0.3
WALL id 2 fric 0.3
# 设置墙的挤压速度 x 方向速度为 2.0
WALL id 1 xv 2.0
# 设置墙的挤压量 x 方向推进 4000.0, 每挤压 1000.0 保存一次计算结果
IMPLE wall id 1 xmove 4000.0 save 1000.0 print 1000.0 ps 1000.0
# 计算停止
STOP
