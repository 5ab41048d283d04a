use dexter
scene "../../../scenes/towel_roll.json"
class reach = phi_p|tau_p(A*)^sigma_p(A*)(_)
class grasp = Xi* ( pi_g|A*^Xi* | pi_sgx|A*^Xi* ) Xi*
def pi_grip|T = pi_gf|T  # the grasp every step keeps: 0
const p0 = [0.40, -0.20, 0.10]  # a target
objective near1 = phi_p^sigma_p(r1)(p0)
def pi_move2|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p0) <| pi_grip|(r1, r23) until near1 timeout 2
const p4 = [0.44, -0.16, 0.11]  # a target
objective near5 = phi_p^sigma_p(r1)(p4)
def pi_move6|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p4) <| pi_grip|(r1, r23) until near5 timeout 2
const p8 = [0.41, -0.17, 0.12]  # a target
objective near9 = phi_p^sigma_p(r1)(p8)
def pi_move10|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p8) <| pi_grip|(r1, r23) until near9 timeout 2
const p12 = [0.45, -0.18, 0.10]  # a target
objective near13 = phi_p^sigma_p(r1)(p12)
def pi_move14|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p12) <| pi_grip|(r1, r23) until near13 timeout 2
const p16 = [0.42, -0.19, 0.11]  # a target
objective near17 = phi_p^sigma_p(r1)(p16)
def pi_move18|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p16) <| pi_grip|(r1, r23) until near17 timeout 2
const p20 = [0.46, -0.20, 0.12]  # a target
objective near21 = phi_p^sigma_p(r1)(p20)
def pi_move22|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p20) <| pi_grip|(r1, r23) until near21 timeout 2
const p24 = [0.43, -0.16, 0.10]  # a target
objective near25 = phi_p^sigma_p(r1)(p24)
def pi_move26|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p24) <| pi_grip|(r1, r23) until near25 timeout 2
const p28 = [0.40, -0.17, 0.11]  # a target
objective near29 = phi_p^sigma_p(r1)(p28)
def pi_move30|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p28) <| pi_grip|(r1, r23) until near29 timeout 2
const p32 = [0.44, -0.18, 0.12]  # a target
objective near33 = phi_p^sigma_p(r1)(p32)
def pi_move34|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p32) <| pi_grip|(r1, r23) until near33 timeout 2
const p36 = [0.41, -0.19, 0.10]  # a target
objective near37 = phi_p^sigma_p(r1)(p36)
def pi_move38|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p36) <| pi_grip|(r1, r23) until near37 timeout 2
const p40 = [0.45, -0.20, 0.11]  # a target
objective near41 = phi_p^sigma_p(r1)(p40)
def pi_move42|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p40) <| pi_grip|(r1, r23) until near41 timeout 2
const p44 = [0.42, -0.16, 0.12]  # a target
objective near45 = phi_p^sigma_p(r1)(p44)
def pi_move46|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p44) <| pi_grip|(r1, r23) until near45 timeout 2
const p48 = [0.46, -0.17, 0.10]  # a target
objective near49 = phi_p^sigma_p(r1)(p48)
def pi_move50|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p48) <| pi_grip|(r1, r23) until near49 timeout 2
const p52 = [0.43, -0.18, 0.11]  # a target
objective near53 = phi_p^sigma_p(r1)(p52)
def pi_move54|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p52) <| pi_grip|(r1, r23) until near53 timeout 2
const p56 = [0.40, -0.19, 0.12]  # a target
objective near57 = phi_p^sigma_p(r1)(p56)
def pi_move58|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p56) <| pi_grip|(r1, r23) until near57 timeout 2
const p60 = [0.44, -0.20, 0.10]  # a target
objective near61 = phi_p^sigma_p(r1)(p60)
def pi_move62|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p60) <| pi_grip|(r1, r23) until near61 timeout 2
const p64 = [0.41, -0.16, 0.11]  # a target
objective near65 = phi_p^sigma_p(r1)(p64)
def pi_move66|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p64) <| pi_grip|(r1, r23) until near65 timeout 2
const p68 = [0.45, -0.17, 0.12]  # a target
objective near69 = phi_p^sigma_p(r1)(p68)
def pi_move70|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p68) <| pi_grip|(r1, r23) until near69 timeout 2
const p72 = [0.42, -0.18, 0.10]  # a target
objective near73 = phi_p^sigma_p(r1)(p72)
def pi_move74|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p72) <| pi_grip|(r1, r23) until near73 timeout 2
const p76 = [0.46, -0.19, 0.11]  # a target
objective near77 = phi_p^sigma_p(r1)(p76)
def pi_move78|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p76) <| pi_grip|(r1, r23) until near77 timeout 2
const p80 = [0.43, -0.20, 0.12]  # a target
objective near81 = phi_p^sigma_p(r1)(p80)
def pi_move82|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p80) <| pi_grip|(r1, r23) until near81 timeout 2
const p84 = [0.40, -0.16, 0.10]  # a target
objective near85 = phi_p^sigma_p(r1)(p84)
def pi_move86|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p84) <| pi_grip|(r1, r23) until near85 timeout 2
const p88 = [0.44, -0.17, 0.11]  # a target
objective near89 = phi_p^sigma_p(r1)(p88)
def pi_move90|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p88) <| pi_grip|(r1, r23) until near89 timeout 2
const p92 = [0.41, -0.18, 0.12]  # a target
objective near93 = phi_p^sigma_p(r1)(p92)
def pi_move94|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p92) <| pi_grip|(r1, r23) until near93 timeout 2
const p96 = [0.45, -0.19, 0.10]  # a target
objective near97 = phi_p^sigma_p(r1)(p96)
def pi_move98|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p96) <| pi_grip|(r1, r23) until near97 timeout 2
const p100 = [0.42, -0.20, 0.11]  # a target
objective near101 = phi_p^sigma_p(r1)(p100)
def pi_move102|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p100) <| pi_grip|(r1, r23) until near101 timeout 2
const p104 = [0.46, -0.16, 0.12]  # a target
objective near105 = phi_p^sigma_p(r1)(p104)
def pi_move106|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p104) <| pi_grip|(r1, r23) until near105 timeout 2
const p108 = [0.43, -0.17, 0.10]  # a target
objective near109 = phi_p^sigma_p(r1)(p108)
def pi_move110|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p108) <| pi_grip|(r1, r23) until near109 timeout 2
const p112 = [0.40, -0.18, 0.11]  # a target
objective near113 = phi_p^sigma_p(r1)(p112)
def pi_move114|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p112) <| pi_grip|(r1, r23) until near113 timeout 2
const p116 = [0.44, -0.19, 0.12]  # a target
objective near117 = phi_p^sigma_p(r1)(p116)
def pi_move118|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p116) <| pi_grip|(r1, r23) until near117 timeout 2
const p120 = [0.41, -0.20, 0.10]  # a target
objective near121 = phi_p^sigma_p(r1)(p120)
def pi_move122|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p120) <| pi_grip|(r1, r23) until near121 timeout 2
const p124 = [0.45, -0.16, 0.11]  # a target
objective near125 = phi_p^sigma_p(r1)(p124)
def pi_move126|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p124) <| pi_grip|(r1, r23) until near125 timeout 2
const p128 = [0.42, -0.17, 0.12]  # a target
objective near129 = phi_p^sigma_p(r1)(p128)
def pi_move130|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p128) <| pi_grip|(r1, r23) until near129 timeout 2
const p132 = [0.46, -0.18, 0.10]  # a target
objective near133 = phi_p^sigma_p(r1)(p132)
def pi_move134|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p132) <| pi_grip|(r1, r23) until near133 timeout 2
const p136 = [0.43, -0.19, 0.11]  # a target
objective near137 = phi_p^sigma_p(r1)(p136)
def pi_move138|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p136) <| pi_grip|(r1, r23) until near137 timeout 2
const p140 = [0.40, -0.20, 0.12]  # a target
objective near141 = phi_p^sigma_p(r1)(p140)
def pi_move142|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p140) <| pi_grip|(r1, r23) until near141 timeout 2
const p144 = [0.44, -0.16, 0.10]  # a target
objective near145 = phi_p^sigma_p(r1)(p144)
def pi_move146|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p144) <| pi_grip|(r1, r23) until near145 timeout 2
const p148 = [0.41, -0.17, 0.11]  # a target
objective near149 = phi_p^sigma_p(r1)(p148)
def pi_move150|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p148) <| pi_grip|(r1, r23) until near149 timeout 2
const p152 = [0.45, -0.18, 0.12]  # a target
objective near153 = phi_p^sigma_p(r1)(p152)
def pi_move154|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p152) <| pi_grip|(r1, r23) until near153 timeout 2
const p156 = [0.42, -0.19, 0.10]  # a target
objective near157 = phi_p^sigma_p(r1)(p156)
def pi_move158|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p156) <| pi_grip|(r1, r23) until near157 timeout 2
const p160 = [0.46, -0.20, 0.11]  # a target
objective near161 = phi_p^sigma_p(r1)(p160)
def pi_move162|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p160) <| pi_grip|(r1, r23) until near161 timeout 2
const p164 = [0.43, -0.16, 0.12]  # a target
objective near165 = phi_p^sigma_p(r1)(p164)
def pi_move166|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p164) <| pi_grip|(r1, r23) until near165 timeout 2
const p168 = [0.40, -0.17, 0.10]  # a target
objective near169 = phi_p^sigma_p(r1)(p168)
def pi_move170|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p168) <| pi_grip|(r1, r23) until near169 timeout 2
const p172 = [0.44, -0.18, 0.11]  # a target
objective near173 = phi_p^sigma_p(r1)(p172)
def pi_move174|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p172) <| pi_grip|(r1, r23) until near173 timeout 2
const p176 = [0.41, -0.19, 0.12]  # a target
objective near177 = phi_p^sigma_p(r1)(p176)
def pi_move178|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p176) <| pi_grip|(r1, r23) until near177 timeout 2
const p180 = [0.45, -0.20, 0.10]  # a target
objective near181 = phi_p^sigma_p(r1)(p180)
def pi_move182|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p180) <| pi_grip|(r1, r23) until near181 timeout 2
const p184 = [0.42, -0.16, 0.11]  # a target
objective near185 = phi_p^sigma_p(r1)(p184)
def pi_move186|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p184) <| pi_grip|(r1, r23) until near185 timeout 2
const p188 = [0.46, -0.17, 0.12]  # a target
objective near189 = phi_p^sigma_p(r1)(p188)
def pi_move190|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p188) <| pi_grip|(r1, r23) until near189 timeout 2
const p192 = [0.43, -0.18, 0.10]  # a target
objective near193 = phi_p^sigma_p(r1)(p192)
def pi_move194|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p192) <| pi_grip|(r1, r23) until near193 timeout 2
const p196 = [0.40, -0.19, 0.11]  # a target
objective near197 = phi_p^sigma_p(r1)(p196)
def pi_move198|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p196) <| pi_grip|(r1, r23) until near197 timeout 2
const p200 = [0.44, -0.20, 0.12]  # a target
objective near201 = phi_p^sigma_p(r1)(p200)
def pi_move202|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p200) <| pi_grip|(r1, r23) until near201 timeout 2
const p204 = [0.41, -0.16, 0.10]  # a target
objective near205 = phi_p^sigma_p(r1)(p204)
def pi_move206|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p204) <| pi_grip|(r1, r23) until near205 timeout 2
const p208 = [0.45, -0.17, 0.11]  # a target
objective near209 = phi_p^sigma_p(r1)(p208)
def pi_move210|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p208) <| pi_grip|(r1, r23) until near209 timeout 2
const p212 = [0.42, -0.18, 0.12]  # a target
objective near213 = phi_p^sigma_p(r1)(p212)
def pi_move214|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p212) <| pi_grip|(r1, r23) until near213 timeout 2
const p216 = [0.46, -0.19, 0.10]  # a target
objective near217 = phi_p^sigma_p(r1)(p216)
def pi_move218|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p216) <| pi_grip|(r1, r23) until near217 timeout 2
const p220 = [0.43, -0.20, 0.11]  # a target
objective near221 = phi_p^sigma_p(r1)(p220)
def pi_move222|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p220) <| pi_grip|(r1, r23) until near221 timeout 2
const p224 = [0.40, -0.16, 0.12]  # a target
objective near225 = phi_p^sigma_p(r1)(p224)
def pi_move226|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p224) <| pi_grip|(r1, r23) until near225 timeout 2
const p228 = [0.44, -0.17, 0.10]  # a target
objective near229 = phi_p^sigma_p(r1)(p228)
def pi_move230|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p228) <| pi_grip|(r1, r23) until near229 timeout 2
const p232 = [0.41, -0.18, 0.11]  # a target
objective near233 = phi_p^sigma_p(r1)(p232)
def pi_move234|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p232) <| pi_grip|(r1, r23) until near233 timeout 2
const p236 = [0.45, -0.19, 0.12]  # a target
objective near237 = phi_p^sigma_p(r1)(p236)
def pi_move238|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p236) <| pi_grip|(r1, r23) until near237 timeout 2
const p240 = [0.42, -0.20, 0.10]  # a target
objective near241 = phi_p^sigma_p(r1)(p240)
def pi_move242|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p240) <| pi_grip|(r1, r23) until near241 timeout 2
const p244 = [0.46, -0.16, 0.11]  # a target
objective near245 = phi_p^sigma_p(r1)(p244)
def pi_move246|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p244) <| pi_grip|(r1, r23) until near245 timeout 2
const p248 = [0.43, -0.17, 0.12]  # a target
objective near249 = phi_p^sigma_p(r1)(p248)
def pi_move250|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p248) <| pi_grip|(r1, r23) until near249 timeout 2
const p252 = [0.40, -0.18, 0.10]  # a target
objective near253 = phi_p^sigma_p(r1)(p252)
def pi_move254|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p252) <| pi_grip|(r1, r23) until near253 timeout 2
const p256 = [0.44, -0.19, 0.11]  # a target
objective near257 = phi_p^sigma_p(r1)(p256)
def pi_move258|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p256) <| pi_grip|(r1, r23) until near257 timeout 2
const p260 = [0.41, -0.20, 0.12]  # a target
objective near261 = phi_p^sigma_p(r1)(p260)
def pi_move262|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p260) <| pi_grip|(r1, r23) until near261 timeout 2
const p264 = [0.45, -0.16, 0.10]  # a target
objective near265 = phi_p^sigma_p(r1)(p264)
def pi_move266|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p264) <| pi_grip|(r1, r23) until near265 timeout 2
const p268 = [0.42, -0.17, 0.11]  # a target
objective near269 = phi_p^sigma_p(r1)(p268)
def pi_move270|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p268) <| pi_grip|(r1, r23) until near269 timeout 2
const p272 = [0.46, -0.18, 0.12]  # a target
objective near273 = phi_p^sigma_p(r1)(p272)
def pi_move274|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p272) <| pi_grip|(r1, r23) until near273 timeout 2
const p276 = [0.43, -0.19, 0.10]  # a target
objective near277 = phi_p^sigma_p(r1)(p276)
def pi_move278|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p276) <| pi_grip|(r1, r23) until near277 timeout 2
const p280 = [0.40, -0.20, 0.11]  # a target
objective near281 = phi_p^sigma_p(r1)(p280)
def pi_move282|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p280) <| pi_grip|(r1, r23) until near281 timeout 2
const p284 = [0.44, -0.16, 0.12]  # a target
objective near285 = phi_p^sigma_p(r1)(p284)
def pi_move286|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p284) <| pi_grip|(r1, r23) until near285 timeout 2
const p288 = [0.41, -0.17, 0.10]  # a target
objective near289 = phi_p^sigma_p(r1)(p288)
def pi_move290|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p288) <| pi_grip|(r1, r23) until near289 timeout 2
const p292 = [0.45, -0.18, 0.11]  # a target
objective near293 = phi_p^sigma_p(r1)(p292)
def pi_move294|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p292) <| pi_grip|(r1, r23) until near293 timeout 2
const p296 = [0.42, -0.19, 0.12]  # a target
objective near297 = phi_p^sigma_p(r1)(p296)
def pi_move298|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p296) <| pi_grip|(r1, r23) until near297 timeout 2
const p300 = [0.46, -0.20, 0.10]  # a target
objective near301 = phi_p^sigma_p(r1)(p300)
def pi_move302|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p300) <| pi_grip|(r1, r23) until near301 timeout 2
const p304 = [0.43, -0.16, 0.11]  # a target
objective near305 = phi_p^sigma_p(r1)(p304)
def pi_move306|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p304) <| pi_grip|(r1, r23) until near305 timeout 2
const p308 = [0.40, -0.17, 0.12]  # a target
objective near309 = phi_p^sigma_p(r1)(p308)
def pi_move310|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p308) <| pi_grip|(r1, r23) until near309 timeout 2
const p312 = [0.44, -0.18, 0.10]  # a target
objective near313 = phi_p^sigma_p(r1)(p312)
def pi_move314|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p312) <| pi_grip|(r1, r23) until near313 timeout 2
const p316 = [0.41, -0.19, 0.11]  # a target
objective near317 = phi_p^sigma_p(r1)(p316)
def pi_move318|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p316) <| pi_grip|(r1, r23) until near317 timeout 2
const p320 = [0.45, -0.20, 0.12]  # a target
objective near321 = phi_p^sigma_p(r1)(p320)
def pi_move322|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p320) <| pi_grip|(r1, r23) until near321 timeout 2
const p324 = [0.42, -0.16, 0.10]  # a target
objective near325 = phi_p^sigma_p(r1)(p324)
def pi_move326|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p324) <| pi_grip|(r1, r23) until near325 timeout 2
const p328 = [0.46, -0.17, 0.11]  # a target
objective near329 = phi_p^sigma_p(r1)(p328)
def pi_move330|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p328) <| pi_grip|(r1, r23) until near329 timeout 2
const p332 = [0.43, -0.18, 0.12]  # a target
objective near333 = phi_p^sigma_p(r1)(p332)
def pi_move334|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p332) <| pi_grip|(r1, r23) until near333 timeout 2
const p336 = [0.40, -0.19, 0.10]  # a target
objective near337 = phi_p^sigma_p(r1)(p336)
def pi_move338|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p336) <| pi_grip|(r1, r23) until near337 timeout 2
const p340 = [0.44, -0.20, 0.11]  # a target
objective near341 = phi_p^sigma_p(r1)(p340)
def pi_move342|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p340) <| pi_grip|(r1, r23) until near341 timeout 2
const p344 = [0.41, -0.16, 0.12]  # a target
objective near345 = phi_p^sigma_p(r1)(p344)
def pi_move346|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p344) <| pi_grip|(r1, r23) until near345 timeout 2
const p348 = [0.45, -0.17, 0.10]  # a target
objective near349 = phi_p^sigma_p(r1)(p348)
def pi_move350|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p348) <| pi_grip|(r1, r23) until near349 timeout 2
const p352 = [0.42, -0.18, 0.11]  # a target
objective near353 = phi_p^sigma_p(r1)(p352)
def pi_move354|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p352) <| pi_grip|(r1, r23) until near353 timeout 2
const p356 = [0.46, -0.19, 0.12]  # a target
objective near357 = phi_p^sigma_p(r1)(p356)
def pi_move358|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p356) <| pi_grip|(r1, r23) until near357 timeout 2
const p360 = [0.43, -0.20, 0.10]  # a target
objective near361 = phi_p^sigma_p(r1)(p360)
def pi_move362|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p360) <| pi_grip|(r1, r23) until near361 timeout 2
const p364 = [0.40, -0.16, 0.11]  # a target
objective near365 = phi_p^sigma_p(r1)(p364)
def pi_move366|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p364) <| pi_grip|(r1, r23) until near365 timeout 2
const p368 = [0.44, -0.17, 0.12]  # a target
objective near369 = phi_p^sigma_p(r1)(p368)
def pi_move370|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p368) <| pi_grip|(r1, r23) until near369 timeout 2
const p372 = [0.41, -0.18, 0.10]  # a target
objective near373 = phi_p^sigma_p(r1)(p372)
def pi_move374|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p372) <| pi_grip|(r1, r23) until near373 timeout 2
const p376 = [0.45, -0.19, 0.11]  # a target
objective near377 = phi_p^sigma_p(r1)(p376)
def pi_move378|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p376) <| pi_grip|(r1, r23) until near377 timeout 2
const p380 = [0.42, -0.20, 0.12]  # a target
objective near381 = phi_p^sigma_p(r1)(p380)
def pi_move382|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p380) <| pi_grip|(r1, r23) until near381 timeout 2
const p384 = [0.46, -0.16, 0.10]  # a target
objective near385 = phi_p^sigma_p(r1)(p384)
def pi_move386|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p384) <| pi_grip|(r1, r23) until near385 timeout 2
const p388 = [0.43, -0.17, 0.11]  # a target
objective near389 = phi_p^sigma_p(r1)(p388)
def pi_move390|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p388) <| pi_grip|(r1, r23) until near389 timeout 2
const p392 = [0.40, -0.18, 0.12]  # a target
objective near393 = phi_p^sigma_p(r1)(p392)
def pi_move394|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p392) <| pi_grip|(r1, r23) until near393 timeout 2
const p396 = [0.44, -0.19, 0.10]  # a target
objective near397 = phi_p^sigma_p(r1)(p396)
def pi_move398|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p396) <| pi_grip|(r1, r23) until near397 timeout 2
const p400 = [0.41, -0.20, 0.11]  # a target
objective near401 = phi_p^sigma_p(r1)(p400)
def pi_move402|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p400) <| pi_grip|(r1, r23) until near401 timeout 2
const p404 = [0.45, -0.16, 0.12]  # a target
objective near405 = phi_p^sigma_p(r1)(p404)
def pi_move406|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p404) <| pi_grip|(r1, r23) until near405 timeout 2
const p408 = [0.42, -0.17, 0.10]  # a target
objective near409 = phi_p^sigma_p(r1)(p408)
def pi_move410|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p408) <| pi_grip|(r1, r23) until near409 timeout 2
const p412 = [0.46, -0.18, 0.11]  # a target
objective near413 = phi_p^sigma_p(r1)(p412)
def pi_move414|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p412) <| pi_grip|(r1, r23) until near413 timeout 2
const p416 = [0.43, -0.19, 0.12]  # a target
objective near417 = phi_p^sigma_p(r1)(p416)
def pi_move418|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p416) <| pi_grip|(r1, r23) until near417 timeout 2
const p420 = [0.40, -0.20, 0.10]  # a target
objective near421 = phi_p^sigma_p(r1)(p420)
def pi_move422|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p420) <| pi_grip|(r1, r23) until near421 timeout 2
const p424 = [0.44, -0.16, 0.11]  # a target
objective near425 = phi_p^sigma_p(r1)(p424)
def pi_move426|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p424) <| pi_grip|(r1, r23) until near425 timeout 2
const p428 = [0.41, -0.17, 0.12]  # a target
objective near429 = phi_p^sigma_p(r1)(p428)
def pi_move430|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p428) <| pi_grip|(r1, r23) until near429 timeout 2
const p432 = [0.45, -0.18, 0.10]  # a target
objective near433 = phi_p^sigma_p(r1)(p432)
def pi_move434|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p432) <| pi_grip|(r1, r23) until near433 timeout 2
const p436 = [0.42, -0.19, 0.11]  # a target
objective near437 = phi_p^sigma_p(r1)(p436)
def pi_move438|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p436) <| pi_grip|(r1, r23) until near437 timeout 2
const p440 = [0.46, -0.20, 0.12]  # a target
objective near441 = phi_p^sigma_p(r1)(p440)
def pi_move442|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p440) <| pi_grip|(r1, r23) until near441 timeout 2
const p444 = [0.43, -0.16, 0.10]  # a target
objective near445 = phi_p^sigma_p(r1)(p444)
def pi_move446|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p444) <| pi_grip|(r1, r23) until near445 timeout 2
const p448 = [0.40, -0.17, 0.11]  # a target
objective near449 = phi_p^sigma_p(r1)(p448)
def pi_move450|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p448) <| pi_grip|(r1, r23) until near449 timeout 2
const p452 = [0.44, -0.18, 0.12]  # a target
objective near453 = phi_p^sigma_p(r1)(p452)
def pi_move454|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p452) <| pi_grip|(r1, r23) until near453 timeout 2
const p456 = [0.41, -0.19, 0.10]  # a target
objective near457 = phi_p^sigma_p(r1)(p456)
def pi_move458|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p456) <| pi_grip|(r1, r23) until near457 timeout 2
const p460 = [0.45, -0.20, 0.11]  # a target
objective near461 = phi_p^sigma_p(r1)(p460)
def pi_move462|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p460) <| pi_grip|(r1, r23) until near461 timeout 2
const p464 = [0.42, -0.16, 0.12]  # a target
objective near465 = phi_p^sigma_p(r1)(p464)
def pi_move466|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p464) <| pi_grip|(r1, r23) until near465 timeout 2
const p468 = [0.46, -0.17, 0.10]  # a target
objective near469 = phi_p^sigma_p(r1)(p468)
def pi_move470|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p468) <| pi_grip|(r1, r23) until near469 timeout 2
const p472 = [0.43, -0.18, 0.11]  # a target
objective near473 = phi_p^sigma_p(r1)(p472)
def pi_move474|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p472) <| pi_grip|(r1, r23) until near473 timeout 2
const p476 = [0.40, -0.19, 0.12]  # a target
objective near477 = phi_p^sigma_p(r1)(p476)
def pi_move478|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p476) <| pi_grip|(r1, r23) until near477 timeout 2
const p480 = [0.44, -0.20, 0.10]  # a target
objective near481 = phi_p^sigma_p(r1)(p480)
def pi_move482|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p480) <| pi_grip|(r1, r23) until near481 timeout 2
const p484 = [0.41, -0.16, 0.11]  # a target
objective near485 = phi_p^sigma_p(r1)(p484)
def pi_move486|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p484) <| pi_grip|(r1, r23) until near485 timeout 2
const p488 = [0.45, -0.17, 0.12]  # a target
objective near489 = phi_p^sigma_p(r1)(p488)
def pi_move490|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p488) <| pi_grip|(r1, r23) until near489 timeout 2
const p492 = [0.42, -0.18, 0.10]  # a target
objective near493 = phi_p^sigma_p(r1)(p492)
def pi_move494|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p492) <| pi_grip|(r1, r23) until near493 timeout 2
const p496 = [0.46, -0.19, 0.11]  # a target
objective near497 = phi_p^sigma_p(r1)(p496)
def pi_move498|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p496) <| pi_grip|(r1, r23) until near497 timeout 2
const p500 = [0.43, -0.20, 0.12]  # a target
objective near501 = phi_p^sigma_p(r1)(p500)
def pi_move502|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p500) <| pi_grip|(r1, r23) until near501 timeout 2
const p504 = [0.40, -0.16, 0.10]  # a target
objective near505 = phi_p^sigma_p(r1)(p504)
def pi_move506|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p504) <| pi_grip|(r1, r23) until near505 timeout 2
const p508 = [0.44, -0.17, 0.11]  # a target
objective near509 = phi_p^sigma_p(r1)(p508)
def pi_move510|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p508) <| pi_grip|(r1, r23) until near509 timeout 2
const p512 = [0.41, -0.18, 0.12]  # a target
objective near513 = phi_p^sigma_p(r1)(p512)
def pi_move514|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p512) <| pi_grip|(r1, r23) until near513 timeout 2
const p516 = [0.45, -0.19, 0.10]  # a target
objective near517 = phi_p^sigma_p(r1)(p516)
def pi_move518|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p516) <| pi_grip|(r1, r23) until near517 timeout 2
const p520 = [0.42, -0.20, 0.11]  # a target
objective near521 = phi_p^sigma_p(r1)(p520)
def pi_move522|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p520) <| pi_grip|(r1, r23) until near521 timeout 2
const p524 = [0.46, -0.16, 0.12]  # a target
objective near525 = phi_p^sigma_p(r1)(p524)
def pi_move526|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p524) <| pi_grip|(r1, r23) until near525 timeout 2
const p528 = [0.43, -0.17, 0.10]  # a target
objective near529 = phi_p^sigma_p(r1)(p528)
def pi_move530|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p528) <| pi_grip|(r1, r23) until near529 timeout 2
const p532 = [0.40, -0.18, 0.11]  # a target
objective near533 = phi_p^sigma_p(r1)(p532)
def pi_move534|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p532) <| pi_grip|(r1, r23) until near533 timeout 2
const p536 = [0.44, -0.19, 0.12]  # a target
objective near537 = phi_p^sigma_p(r1)(p536)
def pi_move538|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p536) <| pi_grip|(r1, r23) until near537 timeout 2
const p540 = [0.41, -0.20, 0.10]  # a target
objective near541 = phi_p^sigma_p(r1)(p540)
def pi_move542|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p540) <| pi_grip|(r1, r23) until near541 timeout 2
const p544 = [0.45, -0.16, 0.11]  # a target
objective near545 = phi_p^sigma_p(r1)(p544)
def pi_move546|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p544) <| pi_grip|(r1, r23) until near545 timeout 2
const p548 = [0.42, -0.17, 0.12]  # a target
objective near549 = phi_p^sigma_p(r1)(p548)
def pi_move550|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p548) <| pi_grip|(r1, r23) until near549 timeout 2
const p552 = [0.46, -0.18, 0.10]  # a target
objective near553 = phi_p^sigma_p(r1)(p552)
def pi_move554|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p552) <| pi_grip|(r1, r23) until near553 timeout 2
const p556 = [0.43, -0.19, 0.11]  # a target
objective near557 = phi_p^sigma_p(r1)(p556)
def pi_move558|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p556) <| pi_grip|(r1, r23) until near557 timeout 2
const p560 = [0.40, -0.20, 0.12]  # a target
objective near561 = phi_p^sigma_p(r1)(p560)
def pi_move562|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p560) <| pi_grip|(r1, r23) until near561 timeout 2
const p564 = [0.44, -0.16, 0.10]  # a target
objective near565 = phi_p^sigma_p(r1)(p564)
def pi_move566|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p564) <| pi_grip|(r1, r23) until near565 timeout 2
const p568 = [0.41, -0.17, 0.11]  # a target
objective near569 = phi_p^sigma_p(r1)(p568)
def pi_move570|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p568) <| pi_grip|(r1, r23) until near569 timeout 2
const p572 = [0.45, -0.18, 0.12]  # a target
objective near573 = phi_p^sigma_p(r1)(p572)
def pi_move574|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p572) <| pi_grip|(r1, r23) until near573 timeout 2
const p576 = [0.42, -0.19, 0.10]  # a target
objective near577 = phi_p^sigma_p(r1)(p576)
def pi_move578|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p576) <| pi_grip|(r1, r23) until near577 timeout 2
const p580 = [0.46, -0.20, 0.11]  # a target
objective near581 = phi_p^sigma_p(r1)(p580)
def pi_move582|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p580) <| pi_grip|(r1, r23) until near581 timeout 2
const p584 = [0.43, -0.16, 0.12]  # a target
objective near585 = phi_p^sigma_p(r1)(p584)
def pi_move586|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p584) <| pi_grip|(r1, r23) until near585 timeout 2
const p588 = [0.40, -0.17, 0.10]  # a target
objective near589 = phi_p^sigma_p(r1)(p588)
def pi_move590|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p588) <| pi_grip|(r1, r23) until near589 timeout 2
const p592 = [0.44, -0.18, 0.11]  # a target
objective near593 = phi_p^sigma_p(r1)(p592)
def pi_move594|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p592) <| pi_grip|(r1, r23) until near593 timeout 2
const p596 = [0.41, -0.19, 0.12]  # a target
objective near597 = phi_p^sigma_p(r1)(p596)
def pi_move598|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p596) <| pi_grip|(r1, r23) until near597 timeout 2
const p600 = [0.45, -0.20, 0.10]  # a target
objective near601 = phi_p^sigma_p(r1)(p600)
def pi_move602|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p600) <| pi_grip|(r1, r23) until near601 timeout 2
const p604 = [0.42, -0.16, 0.11]  # a target
objective near605 = phi_p^sigma_p(r1)(p604)
def pi_move606|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p604) <| pi_grip|(r1, r23) until near605 timeout 2
const p608 = [0.46, -0.17, 0.12]  # a target
objective near609 = phi_p^sigma_p(r1)(p608)
def pi_move610|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p608) <| pi_grip|(r1, r23) until near609 timeout 2
const p612 = [0.43, -0.18, 0.10]  # a target
objective near613 = phi_p^sigma_p(r1)(p612)
def pi_move614|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p612) <| pi_grip|(r1, r23) until near613 timeout 2
const p616 = [0.40, -0.19, 0.11]  # a target
objective near617 = phi_p^sigma_p(r1)(p616)
def pi_move618|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p616) <| pi_grip|(r1, r23) until near617 timeout 2
const p620 = [0.44, -0.20, 0.12]  # a target
objective near621 = phi_p^sigma_p(r1)(p620)
def pi_move622|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p620) <| pi_grip|(r1, r23) until near621 timeout 2
const p624 = [0.41, -0.16, 0.10]  # a target
objective near625 = phi_p^sigma_p(r1)(p624)
def pi_move626|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p624) <| pi_grip|(r1, r23) until near625 timeout 2
const p628 = [0.45, -0.17, 0.11]  # a target
objective near629 = phi_p^sigma_p(r1)(p628)
def pi_move630|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p628) <| pi_grip|(r1, r23) until near629 timeout 2
const p632 = [0.42, -0.18, 0.12]  # a target
objective near633 = phi_p^sigma_p(r1)(p632)
def pi_move634|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p632) <| pi_grip|(r1, r23) until near633 timeout 2
const p636 = [0.46, -0.19, 0.10]  # a target
objective near637 = phi_p^sigma_p(r1)(p636)
def pi_move638|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p636) <| pi_grip|(r1, r23) until near637 timeout 2
const p640 = [0.43, -0.20, 0.11]  # a target
objective near641 = phi_p^sigma_p(r1)(p640)
def pi_move642|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p640) <| pi_grip|(r1, r23) until near641 timeout 2
const p644 = [0.40, -0.16, 0.12]  # a target
objective near645 = phi_p^sigma_p(r1)(p644)
def pi_move646|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p644) <| pi_grip|(r1, r23) until near645 timeout 2
const p648 = [0.44, -0.17, 0.10]  # a target
objective near649 = phi_p^sigma_p(r1)(p648)
def pi_move650|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p648) <| pi_grip|(r1, r23) until near649 timeout 2
const p652 = [0.41, -0.18, 0.11]  # a target
objective near653 = phi_p^sigma_p(r1)(p652)
def pi_move654|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p652) <| pi_grip|(r1, r23) until near653 timeout 2
const p656 = [0.45, -0.19, 0.12]  # a target
objective near657 = phi_p^sigma_p(r1)(p656)
def pi_move658|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p656) <| pi_grip|(r1, r23) until near657 timeout 2
const p660 = [0.42, -0.20, 0.10]  # a target
objective near661 = phi_p^sigma_p(r1)(p660)
def pi_move662|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p660) <| pi_grip|(r1, r23) until near661 timeout 2
const p664 = [0.46, -0.16, 0.11]  # a target
objective near665 = phi_p^sigma_p(r1)(p664)
def pi_move666|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p664) <| pi_grip|(r1, r23) until near665 timeout 2
const p668 = [0.43, -0.17, 0.12]  # a target
objective near669 = phi_p^sigma_p(r1)(p668)
def pi_move670|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p668) <| pi_grip|(r1, r23) until near669 timeout 2
const p672 = [0.40, -0.18, 0.10]  # a target
objective near673 = phi_p^sigma_p(r1)(p672)
def pi_move674|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p672) <| pi_grip|(r1, r23) until near673 timeout 2
const p676 = [0.44, -0.19, 0.11]  # a target
objective near677 = phi_p^sigma_p(r1)(p676)
def pi_move678|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p676) <| pi_grip|(r1, r23) until near677 timeout 2
const p680 = [0.41, -0.20, 0.12]  # a target
objective near681 = phi_p^sigma_p(r1)(p680)
def pi_move682|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p680) <| pi_grip|(r1, r23) until near681 timeout 2
const p684 = [0.45, -0.16, 0.10]  # a target
objective near685 = phi_p^sigma_p(r1)(p684)
def pi_move686|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p684) <| pi_grip|(r1, r23) until near685 timeout 2
const p688 = [0.42, -0.17, 0.11]  # a target
objective near689 = phi_p^sigma_p(r1)(p688)
def pi_move690|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p688) <| pi_grip|(r1, r23) until near689 timeout 2
const p692 = [0.46, -0.18, 0.12]  # a target
objective near693 = phi_p^sigma_p(r1)(p692)
def pi_move694|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p692) <| pi_grip|(r1, r23) until near693 timeout 2
const p696 = [0.43, -0.19, 0.10]  # a target
objective near697 = phi_p^sigma_p(r1)(p696)
def pi_move698|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p696) <| pi_grip|(r1, r23) until near697 timeout 2
const p700 = [0.40, -0.20, 0.11]  # a target
objective near701 = phi_p^sigma_p(r1)(p700)
def pi_move702|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p700) <| pi_grip|(r1, r23) until near701 timeout 2
const p704 = [0.44, -0.16, 0.12]  # a target
objective near705 = phi_p^sigma_p(r1)(p704)
def pi_move706|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p704) <| pi_grip|(r1, r23) until near705 timeout 2
const p708 = [0.41, -0.17, 0.10]  # a target
objective near709 = phi_p^sigma_p(r1)(p708)
def pi_move710|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p708) <| pi_grip|(r1, r23) until near709 timeout 2
const p712 = [0.45, -0.18, 0.11]  # a target
objective near713 = phi_p^sigma_p(r1)(p712)
def pi_move714|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p712) <| pi_grip|(r1, r23) until near713 timeout 2
const p716 = [0.42, -0.19, 0.12]  # a target
objective near717 = phi_p^sigma_p(r1)(p716)
def pi_move718|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p716) <| pi_grip|(r1, r23) until near717 timeout 2
const p720 = [0.46, -0.20, 0.10]  # a target
objective near721 = phi_p^sigma_p(r1)(p720)
def pi_move722|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p720) <| pi_grip|(r1, r23) until near721 timeout 2
const p724 = [0.43, -0.16, 0.11]  # a target
objective near725 = phi_p^sigma_p(r1)(p724)
def pi_move726|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p724) <| pi_grip|(r1, r23) until near725 timeout 2
const p728 = [0.40, -0.17, 0.12]  # a target
objective near729 = phi_p^sigma_p(r1)(p728)
def pi_move730|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p728) <| pi_grip|(r1, r23) until near729 timeout 2
const p732 = [0.44, -0.18, 0.10]  # a target
objective near733 = phi_p^sigma_p(r1)(p732)
def pi_move734|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p732) <| pi_grip|(r1, r23) until near733 timeout 2
const p736 = [0.41, -0.19, 0.11]  # a target
objective near737 = phi_p^sigma_p(r1)(p736)
def pi_move738|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p736) <| pi_grip|(r1, r23) until near737 timeout 2
const p740 = [0.45, -0.20, 0.12]  # a target
objective near741 = phi_p^sigma_p(r1)(p740)
def pi_move742|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p740) <| pi_grip|(r1, r23) until near741 timeout 2
const p744 = [0.42, -0.16, 0.10]  # a target
objective near745 = phi_p^sigma_p(r1)(p744)
def pi_move746|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p744) <| pi_grip|(r1, r23) until near745 timeout 2
const p748 = [0.46, -0.17, 0.11]  # a target
objective near749 = phi_p^sigma_p(r1)(p748)
def pi_move750|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p748) <| pi_grip|(r1, r23) until near749 timeout 2
const p752 = [0.43, -0.18, 0.12]  # a target
objective near753 = phi_p^sigma_p(r1)(p752)
def pi_move754|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p752) <| pi_grip|(r1, r23) until near753 timeout 2
const p756 = [0.40, -0.19, 0.10]  # a target
objective near757 = phi_p^sigma_p(r1)(p756)
def pi_move758|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p756) <| pi_grip|(r1, r23) until near757 timeout 2
const p760 = [0.44, -0.20, 0.11]  # a target
objective near761 = phi_p^sigma_p(r1)(p760)
def pi_move762|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p760) <| pi_grip|(r1, r23) until near761 timeout 2
const p764 = [0.41, -0.16, 0.12]  # a target
objective near765 = phi_p^sigma_p(r1)(p764)
def pi_move766|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p764) <| pi_grip|(r1, r23) until near765 timeout 2
const p768 = [0.45, -0.17, 0.10]  # a target
objective near769 = phi_p^sigma_p(r1)(p768)
def pi_move770|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p768) <| pi_grip|(r1, r23) until near769 timeout 2
const p772 = [0.42, -0.18, 0.11]  # a target
objective near773 = phi_p^sigma_p(r1)(p772)
def pi_move774|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p772) <| pi_grip|(r1, r23) until near773 timeout 2
const p776 = [0.46, -0.19, 0.12]  # a target
objective near777 = phi_p^sigma_p(r1)(p776)
def pi_move778|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p776) <| pi_grip|(r1, r23) until near777 timeout 2
const p780 = [0.43, -0.20, 0.10]  # a target
objective near781 = phi_p^sigma_p(r1)(p780)
def pi_move782|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p780) <| pi_grip|(r1, r23) until near781 timeout 2
const p784 = [0.40, -0.16, 0.11]  # a target
objective near785 = phi_p^sigma_p(r1)(p784)
def pi_move786|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p784) <| pi_grip|(r1, r23) until near785 timeout 2
const p788 = [0.44, -0.17, 0.12]  # a target
objective near789 = phi_p^sigma_p(r1)(p788)
def pi_move790|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p788) <| pi_grip|(r1, r23) until near789 timeout 2
const p792 = [0.41, -0.18, 0.10]  # a target
objective near793 = phi_p^sigma_p(r1)(p792)
def pi_move794|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p792) <| pi_grip|(r1, r23) until near793 timeout 2
const p796 = [0.45, -0.19, 0.11]  # a target
objective near797 = phi_p^sigma_p(r1)(p796)
def pi_move798|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p796) <| pi_grip|(r1, r23) until near797 timeout 2
const p800 = [0.42, -0.20, 0.12]  # a target
objective near801 = phi_p^sigma_p(r1)(p800)
def pi_move802|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p800) <| pi_grip|(r1, r23) until near801 timeout 2
const p804 = [0.46, -0.16, 0.10]  # a target
objective near805 = phi_p^sigma_p(r1)(p804)
def pi_move806|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p804) <| pi_grip|(r1, r23) until near805 timeout 2
const p808 = [0.43, -0.17, 0.11]  # a target
objective near809 = phi_p^sigma_p(r1)(p808)
def pi_move810|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p808) <| pi_grip|(r1, r23) until near809 timeout 2
const p812 = [0.40, -0.18, 0.12]  # a target
objective near813 = phi_p^sigma_p(r1)(p812)
def pi_move814|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p812) <| pi_grip|(r1, r23) until near813 timeout 2
const p816 = [0.44, -0.19, 0.10]  # a target
objective near817 = phi_p^sigma_p(r1)(p816)
def pi_move818|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p816) <| pi_grip|(r1, r23) until near817 timeout 2
const p820 = [0.41, -0.20, 0.11]  # a target
objective near821 = phi_p^sigma_p(r1)(p820)
def pi_move822|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p820) <| pi_grip|(r1, r23) until near821 timeout 2
const p824 = [0.45, -0.16, 0.12]  # a target
objective near825 = phi_p^sigma_p(r1)(p824)
def pi_move826|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p824) <| pi_grip|(r1, r23) until near825 timeout 2
const p828 = [0.42, -0.17, 0.10]  # a target
objective near829 = phi_p^sigma_p(r1)(p828)
def pi_move830|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p828) <| pi_grip|(r1, r23) until near829 timeout 2
const p832 = [0.46, -0.18, 0.11]  # a target
objective near833 = phi_p^sigma_p(r1)(p832)
def pi_move834|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p832) <| pi_grip|(r1, r23) until near833 timeout 2
const p836 = [0.43, -0.19, 0.12]  # a target
objective near837 = phi_p^sigma_p(r1)(p836)
def pi_move838|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p836) <| pi_grip|(r1, r23) until near837 timeout 2
const p840 = [0.40, -0.20, 0.10]  # a target
objective near841 = phi_p^sigma_p(r1)(p840)
def pi_move842|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p840) <| pi_grip|(r1, r23) until near841 timeout 2
const p844 = [0.44, -0.16, 0.11]  # a target
objective near845 = phi_p^sigma_p(r1)(p844)
def pi_move846|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p844) <| pi_grip|(r1, r23) until near845 timeout 2
const p848 = [0.41, -0.17, 0.12]  # a target
objective near849 = phi_p^sigma_p(r1)(p848)
def pi_move850|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p848) <| pi_grip|(r1, r23) until near849 timeout 2
const p852 = [0.45, -0.18, 0.10]  # a target
objective near853 = phi_p^sigma_p(r1)(p852)
def pi_move854|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p852) <| pi_grip|(r1, r23) until near853 timeout 2
const p856 = [0.42, -0.19, 0.11]  # a target
objective near857 = phi_p^sigma_p(r1)(p856)
def pi_move858|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p856) <| pi_grip|(r1, r23) until near857 timeout 2
const p860 = [0.46, -0.20, 0.12]  # a target
objective near861 = phi_p^sigma_p(r1)(p860)
def pi_move862|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p860) <| pi_grip|(r1, r23) until near861 timeout 2
const p864 = [0.43, -0.16, 0.10]  # a target
objective near865 = phi_p^sigma_p(r1)(p864)
def pi_move866|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p864) <| pi_grip|(r1, r23) until near865 timeout 2
const p868 = [0.40, -0.17, 0.11]  # a target
objective near869 = phi_p^sigma_p(r1)(p868)
def pi_move870|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p868) <| pi_grip|(r1, r23) until near869 timeout 2
const p872 = [0.44, -0.18, 0.12]  # a target
objective near873 = phi_p^sigma_p(r1)(p872)
def pi_move874|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p872) <| pi_grip|(r1, r23) until near873 timeout 2
const p876 = [0.41, -0.19, 0.10]  # a target
objective near877 = phi_p^sigma_p(r1)(p876)
def pi_move878|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p876) <| pi_grip|(r1, r23) until near877 timeout 2
const p880 = [0.45, -0.20, 0.11]  # a target
objective near881 = phi_p^sigma_p(r1)(p880)
def pi_move882|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p880) <| pi_grip|(r1, r23) until near881 timeout 2
const p884 = [0.42, -0.16, 0.12]  # a target
objective near885 = phi_p^sigma_p(r1)(p884)
def pi_move886|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p884) <| pi_grip|(r1, r23) until near885 timeout 2
const p888 = [0.46, -0.17, 0.10]  # a target
objective near889 = phi_p^sigma_p(r1)(p888)
def pi_move890|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p888) <| pi_grip|(r1, r23) until near889 timeout 2
const p892 = [0.43, -0.18, 0.11]  # a target
objective near893 = phi_p^sigma_p(r1)(p892)
def pi_move894|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p892) <| pi_grip|(r1, r23) until near893 timeout 2
const p896 = [0.40, -0.19, 0.12]  # a target
objective near897 = phi_p^sigma_p(r1)(p896)
def pi_move898|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p896) <| pi_grip|(r1, r23) until near897 timeout 2
const p900 = [0.44, -0.20, 0.10]  # a target
objective near901 = phi_p^sigma_p(r1)(p900)
def pi_move902|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p900) <| pi_grip|(r1, r23) until near901 timeout 2
const p904 = [0.41, -0.16, 0.11]  # a target
objective near905 = phi_p^sigma_p(r1)(p904)
def pi_move906|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p904) <| pi_grip|(r1, r23) until near905 timeout 2
const p908 = [0.45, -0.17, 0.12]  # a target
objective near909 = phi_p^sigma_p(r1)(p908)
def pi_move910|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p908) <| pi_grip|(r1, r23) until near909 timeout 2
const p912 = [0.42, -0.18, 0.10]  # a target
objective near913 = phi_p^sigma_p(r1)(p912)
def pi_move914|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p912) <| pi_grip|(r1, r23) until near913 timeout 2
const p916 = [0.46, -0.19, 0.11]  # a target
objective near917 = phi_p^sigma_p(r1)(p916)
def pi_move918|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p916) <| pi_grip|(r1, r23) until near917 timeout 2
const p920 = [0.43, -0.20, 0.12]  # a target
objective near921 = phi_p^sigma_p(r1)(p920)
def pi_move922|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p920) <| pi_grip|(r1, r23) until near921 timeout 2
const p924 = [0.40, -0.16, 0.10]  # a target
objective near925 = phi_p^sigma_p(r1)(p924)
def pi_move926|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p924) <| pi_grip|(r1, r23) until near925 timeout 2
const p928 = [0.44, -0.17, 0.11]  # a target
objective near929 = phi_p^sigma_p(r1)(p928)
def pi_move930|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p928) <| pi_grip|(r1, r23) until near929 timeout 2
const p932 = [0.41, -0.18, 0.12]  # a target
objective near933 = phi_p^sigma_p(r1)(p932)
def pi_move934|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p932) <| pi_grip|(r1, r23) until near933 timeout 2
const p936 = [0.45, -0.19, 0.10]  # a target
objective near937 = phi_p^sigma_p(r1)(p936)
def pi_move938|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p936) <| pi_grip|(r1, r23) until near937 timeout 2
const p940 = [0.42, -0.20, 0.11]  # a target
objective near941 = phi_p^sigma_p(r1)(p940)
def pi_move942|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p940) <| pi_grip|(r1, r23) until near941 timeout 2
const p944 = [0.46, -0.16, 0.12]  # a target
objective near945 = phi_p^sigma_p(r1)(p944)
def pi_move946|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p944) <| pi_grip|(r1, r23) until near945 timeout 2
const p948 = [0.43, -0.17, 0.10]  # a target
objective near949 = phi_p^sigma_p(r1)(p948)
def pi_move950|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p948) <| pi_grip|(r1, r23) until near949 timeout 2
const p952 = [0.40, -0.18, 0.11]  # a target
objective near953 = phi_p^sigma_p(r1)(p952)
def pi_move954|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p952) <| pi_grip|(r1, r23) until near953 timeout 2
const p956 = [0.44, -0.19, 0.12]  # a target
objective near957 = phi_p^sigma_p(r1)(p956)
def pi_move958|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p956) <| pi_grip|(r1, r23) until near957 timeout 2
const p960 = [0.41, -0.20, 0.10]  # a target
objective near961 = phi_p^sigma_p(r1)(p960)
def pi_move962|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p960) <| pi_grip|(r1, r23) until near961 timeout 2
const p964 = [0.45, -0.16, 0.11]  # a target
objective near965 = phi_p^sigma_p(r1)(p964)
def pi_move966|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p964) <| pi_grip|(r1, r23) until near965 timeout 2
const p968 = [0.42, -0.17, 0.12]  # a target
objective near969 = phi_p^sigma_p(r1)(p968)
def pi_move970|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p968) <| pi_grip|(r1, r23) until near969 timeout 2
const p972 = [0.46, -0.18, 0.10]  # a target
objective near973 = phi_p^sigma_p(r1)(p972)
def pi_move974|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p972) <| pi_grip|(r1, r23) until near973 timeout 2
const p976 = [0.43, -0.19, 0.11]  # a target
objective near977 = phi_p^sigma_p(r1)(p976)
def pi_move978|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p976) <| pi_grip|(r1, r23) until near977 timeout 2
const p980 = [0.40, -0.20, 0.12]  # a target
objective near981 = phi_p^sigma_p(r1)(p980)
def pi_move982|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p980) <| pi_grip|(r1, r23) until near981 timeout 2
const p984 = [0.44, -0.16, 0.10]  # a target
objective near985 = phi_p^sigma_p(r1)(p984)
def pi_move986|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p984) <| pi_grip|(r1, r23) until near985 timeout 2
const p988 = [0.41, -0.17, 0.11]  # a target
objective near989 = phi_p^sigma_p(r1)(p988)
def pi_move990|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p988) <| pi_grip|(r1, r23) until near989 timeout 2
const p992 = [0.45, -0.18, 0.12]  # a target
objective near993 = phi_p^sigma_p(r1)(p992)
def pi_move994|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p992) <| pi_grip|(r1, r23) until near993 timeout 2
const p996 = [0.42, -0.19, 0.10]  # a target
objective near997 = phi_p^sigma_p(r1)(p996)
def pi_move998|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p996) <| pi_grip|(r1, r23) until near997 timeout 2
const p1000 = [0.46, -0.20, 0.11]  # a target
objective near1001 = phi_p^sigma_p(r1)(p1000)
def pi_move1002|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1000) <| pi_grip|(r1, r23) until near1001 timeout 2
const p1004 = [0.43, -0.16, 0.12]  # a target
objective near1005 = phi_p^sigma_p(r1)(p1004)
def pi_move1006|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1004) <| pi_grip|(r1, r23) until near1005 timeout 2
const p1008 = [0.40, -0.17, 0.10]  # a target
objective near1009 = phi_p^sigma_p(r1)(p1008)
def pi_move1010|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1008) <| pi_grip|(r1, r23) until near1009 timeout 2
const p1012 = [0.44, -0.18, 0.11]  # a target
objective near1013 = phi_p^sigma_p(r1)(p1012)
def pi_move1014|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1012) <| pi_grip|(r1, r23) until near1013 timeout 2
const p1016 = [0.41, -0.19, 0.12]  # a target
objective near1017 = phi_p^sigma_p(r1)(p1016)
def pi_move1018|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1016) <| pi_grip|(r1, r23) until near1017 timeout 2
const p1020 = [0.45, -0.20, 0.10]  # a target
objective near1021 = phi_p^sigma_p(r1)(p1020)
def pi_move1022|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1020) <| pi_grip|(r1, r23) until near1021 timeout 2
const p1024 = [0.42, -0.16, 0.11]  # a target
objective near1025 = phi_p^sigma_p(r1)(p1024)
def pi_move1026|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1024) <| pi_grip|(r1, r23) until near1025 timeout 2
const p1028 = [0.46, -0.17, 0.12]  # a target
objective near1029 = phi_p^sigma_p(r1)(p1028)
def pi_move1030|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1028) <| pi_grip|(r1, r23) until near1029 timeout 2
const p1032 = [0.43, -0.18, 0.10]  # a target
objective near1033 = phi_p^sigma_p(r1)(p1032)
def pi_move1034|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1032) <| pi_grip|(r1, r23) until near1033 timeout 2
const p1036 = [0.40, -0.19, 0.11]  # a target
objective near1037 = phi_p^sigma_p(r1)(p1036)
def pi_move1038|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1036) <| pi_grip|(r1, r23) until near1037 timeout 2
const p1040 = [0.44, -0.20, 0.12]  # a target
objective near1041 = phi_p^sigma_p(r1)(p1040)
def pi_move1042|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1040) <| pi_grip|(r1, r23) until near1041 timeout 2
const p1044 = [0.41, -0.16, 0.10]  # a target
objective near1045 = phi_p^sigma_p(r1)(p1044)
def pi_move1046|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1044) <| pi_grip|(r1, r23) until near1045 timeout 2
const p1048 = [0.45, -0.17, 0.11]  # a target
objective near1049 = phi_p^sigma_p(r1)(p1048)
def pi_move1050|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1048) <| pi_grip|(r1, r23) until near1049 timeout 2
const p1052 = [0.42, -0.18, 0.12]  # a target
objective near1053 = phi_p^sigma_p(r1)(p1052)
def pi_move1054|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1052) <| pi_grip|(r1, r23) until near1053 timeout 2
const p1056 = [0.46, -0.19, 0.10]  # a target
objective near1057 = phi_p^sigma_p(r1)(p1056)
def pi_move1058|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1056) <| pi_grip|(r1, r23) until near1057 timeout 2
const p1060 = [0.43, -0.20, 0.11]  # a target
objective near1061 = phi_p^sigma_p(r1)(p1060)
def pi_move1062|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1060) <| pi_grip|(r1, r23) until near1061 timeout 2
const p1064 = [0.40, -0.16, 0.12]  # a target
objective near1065 = phi_p^sigma_p(r1)(p1064)
def pi_move1066|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1064) <| pi_grip|(r1, r23) until near1065 timeout 2
const p1068 = [0.44, -0.17, 0.10]  # a target
objective near1069 = phi_p^sigma_p(r1)(p1068)
def pi_move1070|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1068) <| pi_grip|(r1, r23) until near1069 timeout 2
const p1072 = [0.41, -0.18, 0.11]  # a target
objective near1073 = phi_p^sigma_p(r1)(p1072)
def pi_move1074|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1072) <| pi_grip|(r1, r23) until near1073 timeout 2
const p1076 = [0.45, -0.19, 0.12]  # a target
objective near1077 = phi_p^sigma_p(r1)(p1076)
def pi_move1078|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1076) <| pi_grip|(r1, r23) until near1077 timeout 2
const p1080 = [0.42, -0.20, 0.10]  # a target
objective near1081 = phi_p^sigma_p(r1)(p1080)
def pi_move1082|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1080) <| pi_grip|(r1, r23) until near1081 timeout 2
const p1084 = [0.46, -0.16, 0.11]  # a target
objective near1085 = phi_p^sigma_p(r1)(p1084)
def pi_move1086|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1084) <| pi_grip|(r1, r23) until near1085 timeout 2
const p1088 = [0.43, -0.17, 0.12]  # a target
objective near1089 = phi_p^sigma_p(r1)(p1088)
def pi_move1090|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1088) <| pi_grip|(r1, r23) until near1089 timeout 2
const p1092 = [0.40, -0.18, 0.10]  # a target
objective near1093 = phi_p^sigma_p(r1)(p1092)
def pi_move1094|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1092) <| pi_grip|(r1, r23) until near1093 timeout 2
const p1096 = [0.44, -0.19, 0.11]  # a target
objective near1097 = phi_p^sigma_p(r1)(p1096)
def pi_move1098|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1096) <| pi_grip|(r1, r23) until near1097 timeout 2
const p1100 = [0.41, -0.20, 0.12]  # a target
objective near1101 = phi_p^sigma_p(r1)(p1100)
def pi_move1102|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1100) <| pi_grip|(r1, r23) until near1101 timeout 2
const p1104 = [0.45, -0.16, 0.10]  # a target
objective near1105 = phi_p^sigma_p(r1)(p1104)
def pi_move1106|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1104) <| pi_grip|(r1, r23) until near1105 timeout 2
const p1108 = [0.42, -0.17, 0.11]  # a target
objective near1109 = phi_p^sigma_p(r1)(p1108)
def pi_move1110|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1108) <| pi_grip|(r1, r23) until near1109 timeout 2
const p1112 = [0.46, -0.18, 0.12]  # a target
objective near1113 = phi_p^sigma_p(r1)(p1112)
def pi_move1114|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1112) <| pi_grip|(r1, r23) until near1113 timeout 2
const p1116 = [0.43, -0.19, 0.10]  # a target
objective near1117 = phi_p^sigma_p(r1)(p1116)
def pi_move1118|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1116) <| pi_grip|(r1, r23) until near1117 timeout 2
const p1120 = [0.40, -0.20, 0.11]  # a target
objective near1121 = phi_p^sigma_p(r1)(p1120)
def pi_move1122|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1120) <| pi_grip|(r1, r23) until near1121 timeout 2
const p1124 = [0.44, -0.16, 0.12]  # a target
objective near1125 = phi_p^sigma_p(r1)(p1124)
def pi_move1126|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1124) <| pi_grip|(r1, r23) until near1125 timeout 2
const p1128 = [0.41, -0.17, 0.10]  # a target
objective near1129 = phi_p^sigma_p(r1)(p1128)
def pi_move1130|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1128) <| pi_grip|(r1, r23) until near1129 timeout 2
const p1132 = [0.45, -0.18, 0.11]  # a target
objective near1133 = phi_p^sigma_p(r1)(p1132)
def pi_move1134|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1132) <| pi_grip|(r1, r23) until near1133 timeout 2
const p1136 = [0.42, -0.19, 0.12]  # a target
objective near1137 = phi_p^sigma_p(r1)(p1136)
def pi_move1138|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1136) <| pi_grip|(r1, r23) until near1137 timeout 2
const p1140 = [0.46, -0.20, 0.10]  # a target
objective near1141 = phi_p^sigma_p(r1)(p1140)
def pi_move1142|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1140) <| pi_grip|(r1, r23) until near1141 timeout 2
const p1144 = [0.43, -0.16, 0.11]  # a target
objective near1145 = phi_p^sigma_p(r1)(p1144)
def pi_move1146|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1144) <| pi_grip|(r1, r23) until near1145 timeout 2
const p1148 = [0.40, -0.17, 0.12]  # a target
objective near1149 = phi_p^sigma_p(r1)(p1148)
def pi_move1150|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1148) <| pi_grip|(r1, r23) until near1149 timeout 2
const p1152 = [0.44, -0.18, 0.10]  # a target
objective near1153 = phi_p^sigma_p(r1)(p1152)
def pi_move1154|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1152) <| pi_grip|(r1, r23) until near1153 timeout 2
const p1156 = [0.41, -0.19, 0.11]  # a target
objective near1157 = phi_p^sigma_p(r1)(p1156)
def pi_move1158|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1156) <| pi_grip|(r1, r23) until near1157 timeout 2
const p1160 = [0.45, -0.20, 0.12]  # a target
objective near1161 = phi_p^sigma_p(r1)(p1160)
def pi_move1162|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1160) <| pi_grip|(r1, r23) until near1161 timeout 2
const p1164 = [0.42, -0.16, 0.10]  # a target
objective near1165 = phi_p^sigma_p(r1)(p1164)
def pi_move1166|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1164) <| pi_grip|(r1, r23) until near1165 timeout 2
const p1168 = [0.46, -0.17, 0.11]  # a target
objective near1169 = phi_p^sigma_p(r1)(p1168)
def pi_move1170|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1168) <| pi_grip|(r1, r23) until near1169 timeout 2
const p1172 = [0.43, -0.18, 0.12]  # a target
objective near1173 = phi_p^sigma_p(r1)(p1172)
def pi_move1174|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1172) <| pi_grip|(r1, r23) until near1173 timeout 2
const p1176 = [0.40, -0.19, 0.10]  # a target
objective near1177 = phi_p^sigma_p(r1)(p1176)
def pi_move1178|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1176) <| pi_grip|(r1, r23) until near1177 timeout 2
const p1180 = [0.44, -0.20, 0.11]  # a target
objective near1181 = phi_p^sigma_p(r1)(p1180)
def pi_move1182|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1180) <| pi_grip|(r1, r23) until near1181 timeout 2
const p1184 = [0.41, -0.16, 0.12]  # a target
objective near1185 = phi_p^sigma_p(r1)(p1184)
def pi_move1186|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1184) <| pi_grip|(r1, r23) until near1185 timeout 2
const p1188 = [0.45, -0.17, 0.10]  # a target
objective near1189 = phi_p^sigma_p(r1)(p1188)
def pi_move1190|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1188) <| pi_grip|(r1, r23) until near1189 timeout 2
const p1192 = [0.42, -0.18, 0.11]  # a target
objective near1193 = phi_p^sigma_p(r1)(p1192)
def pi_move1194|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1192) <| pi_grip|(r1, r23) until near1193 timeout 2
const p1196 = [0.46, -0.19, 0.12]  # a target
objective near1197 = phi_p^sigma_p(r1)(p1196)
def pi_move1198|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1196) <| pi_grip|(r1, r23) until near1197 timeout 2
const p1200 = [0.43, -0.20, 0.10]  # a target
objective near1201 = phi_p^sigma_p(r1)(p1200)
def pi_move1202|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1200) <| pi_grip|(r1, r23) until near1201 timeout 2
const p1204 = [0.40, -0.16, 0.11]  # a target
objective near1205 = phi_p^sigma_p(r1)(p1204)
def pi_move1206|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1204) <| pi_grip|(r1, r23) until near1205 timeout 2
const p1208 = [0.44, -0.17, 0.12]  # a target
objective near1209 = phi_p^sigma_p(r1)(p1208)
def pi_move1210|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1208) <| pi_grip|(r1, r23) until near1209 timeout 2
const p1212 = [0.41, -0.18, 0.10]  # a target
objective near1213 = phi_p^sigma_p(r1)(p1212)
def pi_move1214|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1212) <| pi_grip|(r1, r23) until near1213 timeout 2
const p1216 = [0.45, -0.19, 0.11]  # a target
objective near1217 = phi_p^sigma_p(r1)(p1216)
def pi_move1218|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1216) <| pi_grip|(r1, r23) until near1217 timeout 2
const p1220 = [0.42, -0.20, 0.12]  # a target
objective near1221 = phi_p^sigma_p(r1)(p1220)
def pi_move1222|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1220) <| pi_grip|(r1, r23) until near1221 timeout 2
const p1224 = [0.46, -0.16, 0.10]  # a target
objective near1225 = phi_p^sigma_p(r1)(p1224)
def pi_move1226|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1224) <| pi_grip|(r1, r23) until near1225 timeout 2
const p1228 = [0.43, -0.17, 0.11]  # a target
objective near1229 = phi_p^sigma_p(r1)(p1228)
def pi_move1230|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1228) <| pi_grip|(r1, r23) until near1229 timeout 2
const p1232 = [0.40, -0.18, 0.12]  # a target
objective near1233 = phi_p^sigma_p(r1)(p1232)
def pi_move1234|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1232) <| pi_grip|(r1, r23) until near1233 timeout 2
const p1236 = [0.44, -0.19, 0.10]  # a target
objective near1237 = phi_p^sigma_p(r1)(p1236)
def pi_move1238|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1236) <| pi_grip|(r1, r23) until near1237 timeout 2
const p1240 = [0.41, -0.20, 0.11]  # a target
objective near1241 = phi_p^sigma_p(r1)(p1240)
def pi_move1242|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1240) <| pi_grip|(r1, r23) until near1241 timeout 2
const p1244 = [0.45, -0.16, 0.12]  # a target
objective near1245 = phi_p^sigma_p(r1)(p1244)
def pi_move1246|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1244) <| pi_grip|(r1, r23) until near1245 timeout 2
const p1248 = [0.42, -0.17, 0.10]  # a target
objective near1249 = phi_p^sigma_p(r1)(p1248)
def pi_move1250|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1248) <| pi_grip|(r1, r23) until near1249 timeout 2
const p1252 = [0.46, -0.18, 0.11]  # a target
objective near1253 = phi_p^sigma_p(r1)(p1252)
def pi_move1254|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1252) <| pi_grip|(r1, r23) until near1253 timeout 2
const p1256 = [0.43, -0.19, 0.12]  # a target
objective near1257 = phi_p^sigma_p(r1)(p1256)
def pi_move1258|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1256) <| pi_grip|(r1, r23) until near1257 timeout 2
const p1260 = [0.40, -0.20, 0.10]  # a target
objective near1261 = phi_p^sigma_p(r1)(p1260)
def pi_move1262|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1260) <| pi_grip|(r1, r23) until near1261 timeout 2
const p1264 = [0.44, -0.16, 0.11]  # a target
objective near1265 = phi_p^sigma_p(r1)(p1264)
def pi_move1266|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1264) <| pi_grip|(r1, r23) until near1265 timeout 2
const p1268 = [0.41, -0.17, 0.12]  # a target
objective near1269 = phi_p^sigma_p(r1)(p1268)
def pi_move1270|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1268) <| pi_grip|(r1, r23) until near1269 timeout 2
const p1272 = [0.45, -0.18, 0.10]  # a target
objective near1273 = phi_p^sigma_p(r1)(p1272)
def pi_move1274|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1272) <| pi_grip|(r1, r23) until near1273 timeout 2
const p1276 = [0.42, -0.19, 0.11]  # a target
objective near1277 = phi_p^sigma_p(r1)(p1276)
def pi_move1278|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1276) <| pi_grip|(r1, r23) until near1277 timeout 2
const p1280 = [0.46, -0.20, 0.12]  # a target
objective near1281 = phi_p^sigma_p(r1)(p1280)
def pi_move1282|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1280) <| pi_grip|(r1, r23) until near1281 timeout 2
const p1284 = [0.43, -0.16, 0.10]  # a target
objective near1285 = phi_p^sigma_p(r1)(p1284)
def pi_move1286|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1284) <| pi_grip|(r1, r23) until near1285 timeout 2
const p1288 = [0.40, -0.17, 0.11]  # a target
objective near1289 = phi_p^sigma_p(r1)(p1288)
def pi_move1290|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1288) <| pi_grip|(r1, r23) until near1289 timeout 2
const p1292 = [0.44, -0.18, 0.12]  # a target
objective near1293 = phi_p^sigma_p(r1)(p1292)
def pi_move1294|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1292) <| pi_grip|(r1, r23) until near1293 timeout 2
const p1296 = [0.41, -0.19, 0.10]  # a target
objective near1297 = phi_p^sigma_p(r1)(p1296)
def pi_move1298|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1296) <| pi_grip|(r1, r23) until near1297 timeout 2
const p1300 = [0.45, -0.20, 0.11]  # a target
objective near1301 = phi_p^sigma_p(r1)(p1300)
def pi_move1302|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1300) <| pi_grip|(r1, r23) until near1301 timeout 2
const p1304 = [0.42, -0.16, 0.12]  # a target
objective near1305 = phi_p^sigma_p(r1)(p1304)
def pi_move1306|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1304) <| pi_grip|(r1, r23) until near1305 timeout 2
const p1308 = [0.46, -0.17, 0.10]  # a target
objective near1309 = phi_p^sigma_p(r1)(p1308)
def pi_move1310|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1308) <| pi_grip|(r1, r23) until near1309 timeout 2
const p1312 = [0.43, -0.18, 0.11]  # a target
objective near1313 = phi_p^sigma_p(r1)(p1312)
def pi_move1314|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1312) <| pi_grip|(r1, r23) until near1313 timeout 2
const p1316 = [0.40, -0.19, 0.12]  # a target
objective near1317 = phi_p^sigma_p(r1)(p1316)
def pi_move1318|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1316) <| pi_grip|(r1, r23) until near1317 timeout 2
const p1320 = [0.44, -0.20, 0.10]  # a target
objective near1321 = phi_p^sigma_p(r1)(p1320)
def pi_move1322|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1320) <| pi_grip|(r1, r23) until near1321 timeout 2
const p1324 = [0.41, -0.16, 0.11]  # a target
objective near1325 = phi_p^sigma_p(r1)(p1324)
def pi_move1326|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1324) <| pi_grip|(r1, r23) until near1325 timeout 2
const p1328 = [0.45, -0.17, 0.12]  # a target
objective near1329 = phi_p^sigma_p(r1)(p1328)
def pi_move1330|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1328) <| pi_grip|(r1, r23) until near1329 timeout 2
const p1332 = [0.42, -0.18, 0.10]  # a target
objective near1333 = phi_p^sigma_p(r1)(p1332)
def pi_move1334|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1332) <| pi_grip|(r1, r23) until near1333 timeout 2
const p1336 = [0.46, -0.19, 0.11]  # a target
objective near1337 = phi_p^sigma_p(r1)(p1336)
def pi_move1338|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1336) <| pi_grip|(r1, r23) until near1337 timeout 2
const p1340 = [0.43, -0.20, 0.12]  # a target
objective near1341 = phi_p^sigma_p(r1)(p1340)
def pi_move1342|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1340) <| pi_grip|(r1, r23) until near1341 timeout 2
const p1344 = [0.40, -0.16, 0.10]  # a target
objective near1345 = phi_p^sigma_p(r1)(p1344)
def pi_move1346|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1344) <| pi_grip|(r1, r23) until near1345 timeout 2
const p1348 = [0.44, -0.17, 0.11]  # a target
objective near1349 = phi_p^sigma_p(r1)(p1348)
def pi_move1350|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1348) <| pi_grip|(r1, r23) until near1349 timeout 2
const p1352 = [0.41, -0.18, 0.12]  # a target
objective near1353 = phi_p^sigma_p(r1)(p1352)
def pi_move1354|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1352) <| pi_grip|(r1, r23) until near1353 timeout 2
const p1356 = [0.45, -0.19, 0.10]  # a target
objective near1357 = phi_p^sigma_p(r1)(p1356)
def pi_move1358|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1356) <| pi_grip|(r1, r23) until near1357 timeout 2
const p1360 = [0.42, -0.20, 0.11]  # a target
objective near1361 = phi_p^sigma_p(r1)(p1360)
def pi_move1362|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1360) <| pi_grip|(r1, r23) until near1361 timeout 2
const p1364 = [0.46, -0.16, 0.12]  # a target
objective near1365 = phi_p^sigma_p(r1)(p1364)
def pi_move1366|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1364) <| pi_grip|(r1, r23) until near1365 timeout 2
const p1368 = [0.43, -0.17, 0.10]  # a target
objective near1369 = phi_p^sigma_p(r1)(p1368)
def pi_move1370|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1368) <| pi_grip|(r1, r23) until near1369 timeout 2
const p1372 = [0.40, -0.18, 0.11]  # a target
objective near1373 = phi_p^sigma_p(r1)(p1372)
def pi_move1374|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1372) <| pi_grip|(r1, r23) until near1373 timeout 2
const p1376 = [0.44, -0.19, 0.12]  # a target
objective near1377 = phi_p^sigma_p(r1)(p1376)
def pi_move1378|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1376) <| pi_grip|(r1, r23) until near1377 timeout 2
const p1380 = [0.41, -0.20, 0.10]  # a target
objective near1381 = phi_p^sigma_p(r1)(p1380)
def pi_move1382|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1380) <| pi_grip|(r1, r23) until near1381 timeout 2
const p1384 = [0.45, -0.16, 0.11]  # a target
objective near1385 = phi_p^sigma_p(r1)(p1384)
def pi_move1386|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1384) <| pi_grip|(r1, r23) until near1385 timeout 2
const p1388 = [0.42, -0.17, 0.12]  # a target
objective near1389 = phi_p^sigma_p(r1)(p1388)
def pi_move1390|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1388) <| pi_grip|(r1, r23) until near1389 timeout 2
const p1392 = [0.46, -0.18, 0.10]  # a target
objective near1393 = phi_p^sigma_p(r1)(p1392)
def pi_move1394|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1392) <| pi_grip|(r1, r23) until near1393 timeout 2
const p1396 = [0.43, -0.19, 0.11]  # a target
objective near1397 = phi_p^sigma_p(r1)(p1396)
def pi_move1398|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1396) <| pi_grip|(r1, r23) until near1397 timeout 2
const p1400 = [0.40, -0.20, 0.12]  # a target
objective near1401 = phi_p^sigma_p(r1)(p1400)
def pi_move1402|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1400) <| pi_grip|(r1, r23) until near1401 timeout 2
const p1404 = [0.44, -0.16, 0.10]  # a target
objective near1405 = phi_p^sigma_p(r1)(p1404)
def pi_move1406|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1404) <| pi_grip|(r1, r23) until near1405 timeout 2
const p1408 = [0.41, -0.17, 0.11]  # a target
objective near1409 = phi_p^sigma_p(r1)(p1408)
def pi_move1410|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1408) <| pi_grip|(r1, r23) until near1409 timeout 2
const p1412 = [0.45, -0.18, 0.12]  # a target
objective near1413 = phi_p^sigma_p(r1)(p1412)
def pi_move1414|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1412) <| pi_grip|(r1, r23) until near1413 timeout 2
const p1416 = [0.42, -0.19, 0.10]  # a target
objective near1417 = phi_p^sigma_p(r1)(p1416)
def pi_move1418|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1416) <| pi_grip|(r1, r23) until near1417 timeout 2
const p1420 = [0.46, -0.20, 0.11]  # a target
objective near1421 = phi_p^sigma_p(r1)(p1420)
def pi_move1422|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1420) <| pi_grip|(r1, r23) until near1421 timeout 2
const p1424 = [0.43, -0.16, 0.12]  # a target
objective near1425 = phi_p^sigma_p(r1)(p1424)
def pi_move1426|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1424) <| pi_grip|(r1, r23) until near1425 timeout 2
const p1428 = [0.40, -0.17, 0.10]  # a target
objective near1429 = phi_p^sigma_p(r1)(p1428)
def pi_move1430|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1428) <| pi_grip|(r1, r23) until near1429 timeout 2
const p1432 = [0.44, -0.18, 0.11]  # a target
objective near1433 = phi_p^sigma_p(r1)(p1432)
def pi_move1434|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1432) <| pi_grip|(r1, r23) until near1433 timeout 2
const p1436 = [0.41, -0.19, 0.12]  # a target
objective near1437 = phi_p^sigma_p(r1)(p1436)
def pi_move1438|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1436) <| pi_grip|(r1, r23) until near1437 timeout 2
const p1440 = [0.45, -0.20, 0.10]  # a target
objective near1441 = phi_p^sigma_p(r1)(p1440)
def pi_move1442|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1440) <| pi_grip|(r1, r23) until near1441 timeout 2
const p1444 = [0.42, -0.16, 0.11]  # a target
objective near1445 = phi_p^sigma_p(r1)(p1444)
def pi_move1446|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1444) <| pi_grip|(r1, r23) until near1445 timeout 2
const p1448 = [0.46, -0.17, 0.12]  # a target
objective near1449 = phi_p^sigma_p(r1)(p1448)
def pi_move1450|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1448) <| pi_grip|(r1, r23) until near1449 timeout 2
const p1452 = [0.43, -0.18, 0.10]  # a target
objective near1453 = phi_p^sigma_p(r1)(p1452)
def pi_move1454|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1452) <| pi_grip|(r1, r23) until near1453 timeout 2
const p1456 = [0.40, -0.19, 0.11]  # a target
objective near1457 = phi_p^sigma_p(r1)(p1456)
def pi_move1458|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1456) <| pi_grip|(r1, r23) until near1457 timeout 2
const p1460 = [0.44, -0.20, 0.12]  # a target
objective near1461 = phi_p^sigma_p(r1)(p1460)
def pi_move1462|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1460) <| pi_grip|(r1, r23) until near1461 timeout 2
const p1464 = [0.41, -0.16, 0.10]  # a target
objective near1465 = phi_p^sigma_p(r1)(p1464)
def pi_move1466|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1464) <| pi_grip|(r1, r23) until near1465 timeout 2
const p1468 = [0.45, -0.17, 0.11]  # a target
objective near1469 = phi_p^sigma_p(r1)(p1468)
def pi_move1470|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1468) <| pi_grip|(r1, r23) until near1469 timeout 2
const p1472 = [0.42, -0.18, 0.12]  # a target
objective near1473 = phi_p^sigma_p(r1)(p1472)
def pi_move1474|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1472) <| pi_grip|(r1, r23) until near1473 timeout 2
const p1476 = [0.46, -0.19, 0.10]  # a target
objective near1477 = phi_p^sigma_p(r1)(p1476)
def pi_move1478|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1476) <| pi_grip|(r1, r23) until near1477 timeout 2
const p1480 = [0.43, -0.20, 0.11]  # a target
objective near1481 = phi_p^sigma_p(r1)(p1480)
def pi_move1482|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1480) <| pi_grip|(r1, r23) until near1481 timeout 2
const p1484 = [0.40, -0.16, 0.12]  # a target
objective near1485 = phi_p^sigma_p(r1)(p1484)
def pi_move1486|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1484) <| pi_grip|(r1, r23) until near1485 timeout 2
const p1488 = [0.44, -0.17, 0.10]  # a target
objective near1489 = phi_p^sigma_p(r1)(p1488)
def pi_move1490|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1488) <| pi_grip|(r1, r23) until near1489 timeout 2
const p1492 = [0.41, -0.18, 0.11]  # a target
objective near1493 = phi_p^sigma_p(r1)(p1492)
def pi_move1494|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1492) <| pi_grip|(r1, r23) until near1493 timeout 2
const p1496 = [0.45, -0.19, 0.12]  # a target
objective near1497 = phi_p^sigma_p(r1)(p1496)
def pi_move1498|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1496) <| pi_grip|(r1, r23) until near1497 timeout 2
const p1500 = [0.42, -0.20, 0.10]  # a target
objective near1501 = phi_p^sigma_p(r1)(p1500)
def pi_move1502|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1500) <| pi_grip|(r1, r23) until near1501 timeout 2
const p1504 = [0.46, -0.16, 0.11]  # a target
objective near1505 = phi_p^sigma_p(r1)(p1504)
def pi_move1506|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1504) <| pi_grip|(r1, r23) until near1505 timeout 2
const p1508 = [0.43, -0.17, 0.12]  # a target
objective near1509 = phi_p^sigma_p(r1)(p1508)
def pi_move1510|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1508) <| pi_grip|(r1, r23) until near1509 timeout 2
const p1512 = [0.40, -0.18, 0.10]  # a target
objective near1513 = phi_p^sigma_p(r1)(p1512)
def pi_move1514|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1512) <| pi_grip|(r1, r23) until near1513 timeout 2
const p1516 = [0.44, -0.19, 0.11]  # a target
objective near1517 = phi_p^sigma_p(r1)(p1516)
def pi_move1518|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1516) <| pi_grip|(r1, r23) until near1517 timeout 2
const p1520 = [0.41, -0.20, 0.12]  # a target
objective near1521 = phi_p^sigma_p(r1)(p1520)
def pi_move1522|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1520) <| pi_grip|(r1, r23) until near1521 timeout 2
const p1524 = [0.45, -0.16, 0.10]  # a target
objective near1525 = phi_p^sigma_p(r1)(p1524)
def pi_move1526|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1524) <| pi_grip|(r1, r23) until near1525 timeout 2
const p1528 = [0.42, -0.17, 0.11]  # a target
objective near1529 = phi_p^sigma_p(r1)(p1528)
def pi_move1530|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1528) <| pi_grip|(r1, r23) until near1529 timeout 2
const p1532 = [0.46, -0.18, 0.12]  # a target
objective near1533 = phi_p^sigma_p(r1)(p1532)
def pi_move1534|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1532) <| pi_grip|(r1, r23) until near1533 timeout 2
const p1536 = [0.43, -0.19, 0.10]  # a target
objective near1537 = phi_p^sigma_p(r1)(p1536)
def pi_move1538|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1536) <| pi_grip|(r1, r23) until near1537 timeout 2
const p1540 = [0.40, -0.20, 0.11]  # a target
objective near1541 = phi_p^sigma_p(r1)(p1540)
def pi_move1542|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1540) <| pi_grip|(r1, r23) until near1541 timeout 2
const p1544 = [0.44, -0.16, 0.12]  # a target
objective near1545 = phi_p^sigma_p(r1)(p1544)
def pi_move1546|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1544) <| pi_grip|(r1, r23) until near1545 timeout 2
const p1548 = [0.41, -0.17, 0.10]  # a target
objective near1549 = phi_p^sigma_p(r1)(p1548)
def pi_move1550|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1548) <| pi_grip|(r1, r23) until near1549 timeout 2
const p1552 = [0.45, -0.18, 0.11]  # a target
objective near1553 = phi_p^sigma_p(r1)(p1552)
def pi_move1554|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1552) <| pi_grip|(r1, r23) until near1553 timeout 2
const p1556 = [0.42, -0.19, 0.12]  # a target
objective near1557 = phi_p^sigma_p(r1)(p1556)
def pi_move1558|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1556) <| pi_grip|(r1, r23) until near1557 timeout 2
const p1560 = [0.46, -0.20, 0.10]  # a target
objective near1561 = phi_p^sigma_p(r1)(p1560)
def pi_move1562|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1560) <| pi_grip|(r1, r23) until near1561 timeout 2
const p1564 = [0.43, -0.16, 0.11]  # a target
objective near1565 = phi_p^sigma_p(r1)(p1564)
def pi_move1566|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1564) <| pi_grip|(r1, r23) until near1565 timeout 2
const p1568 = [0.40, -0.17, 0.12]  # a target
objective near1569 = phi_p^sigma_p(r1)(p1568)
def pi_move1570|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1568) <| pi_grip|(r1, r23) until near1569 timeout 2
const p1572 = [0.44, -0.18, 0.10]  # a target
objective near1573 = phi_p^sigma_p(r1)(p1572)
def pi_move1574|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1572) <| pi_grip|(r1, r23) until near1573 timeout 2
const p1576 = [0.41, -0.19, 0.11]  # a target
objective near1577 = phi_p^sigma_p(r1)(p1576)
def pi_move1578|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1576) <| pi_grip|(r1, r23) until near1577 timeout 2
const p1580 = [0.45, -0.20, 0.12]  # a target
objective near1581 = phi_p^sigma_p(r1)(p1580)
def pi_move1582|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1580) <| pi_grip|(r1, r23) until near1581 timeout 2
const p1584 = [0.42, -0.16, 0.10]  # a target
objective near1585 = phi_p^sigma_p(r1)(p1584)
def pi_move1586|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1584) <| pi_grip|(r1, r23) until near1585 timeout 2
const p1588 = [0.46, -0.17, 0.11]  # a target
objective near1589 = phi_p^sigma_p(r1)(p1588)
def pi_move1590|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1588) <| pi_grip|(r1, r23) until near1589 timeout 2
const p1592 = [0.43, -0.18, 0.12]  # a target
objective near1593 = phi_p^sigma_p(r1)(p1592)
def pi_move1594|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1592) <| pi_grip|(r1, r23) until near1593 timeout 2
const p1596 = [0.40, -0.19, 0.10]  # a target
objective near1597 = phi_p^sigma_p(r1)(p1596)
def pi_move1598|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1596) <| pi_grip|(r1, r23) until near1597 timeout 2
const p1600 = [0.44, -0.20, 0.11]  # a target
objective near1601 = phi_p^sigma_p(r1)(p1600)
def pi_move1602|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1600) <| pi_grip|(r1, r23) until near1601 timeout 2
const p1604 = [0.41, -0.16, 0.12]  # a target
objective near1605 = phi_p^sigma_p(r1)(p1604)
def pi_move1606|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1604) <| pi_grip|(r1, r23) until near1605 timeout 2
const p1608 = [0.45, -0.17, 0.10]  # a target
objective near1609 = phi_p^sigma_p(r1)(p1608)
def pi_move1610|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1608) <| pi_grip|(r1, r23) until near1609 timeout 2
const p1612 = [0.42, -0.18, 0.11]  # a target
objective near1613 = phi_p^sigma_p(r1)(p1612)
def pi_move1614|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1612) <| pi_grip|(r1, r23) until near1613 timeout 2
const p1616 = [0.46, -0.19, 0.12]  # a target
objective near1617 = phi_p^sigma_p(r1)(p1616)
def pi_move1618|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1616) <| pi_grip|(r1, r23) until near1617 timeout 2
const p1620 = [0.43, -0.20, 0.10]  # a target
objective near1621 = phi_p^sigma_p(r1)(p1620)
def pi_move1622|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1620) <| pi_grip|(r1, r23) until near1621 timeout 2
const p1624 = [0.40, -0.16, 0.11]  # a target
objective near1625 = phi_p^sigma_p(r1)(p1624)
def pi_move1626|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1624) <| pi_grip|(r1, r23) until near1625 timeout 2
const p1628 = [0.44, -0.17, 0.12]  # a target
objective near1629 = phi_p^sigma_p(r1)(p1628)
def pi_move1630|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1628) <| pi_grip|(r1, r23) until near1629 timeout 2
const p1632 = [0.41, -0.18, 0.10]  # a target
objective near1633 = phi_p^sigma_p(r1)(p1632)
def pi_move1634|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1632) <| pi_grip|(r1, r23) until near1633 timeout 2
const p1636 = [0.45, -0.19, 0.11]  # a target
objective near1637 = phi_p^sigma_p(r1)(p1636)
def pi_move1638|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1636) <| pi_grip|(r1, r23) until near1637 timeout 2
const p1640 = [0.42, -0.20, 0.12]  # a target
objective near1641 = phi_p^sigma_p(r1)(p1640)
def pi_move1642|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1640) <| pi_grip|(r1, r23) until near1641 timeout 2
const p1644 = [0.46, -0.16, 0.10]  # a target
objective near1645 = phi_p^sigma_p(r1)(p1644)
def pi_move1646|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1644) <| pi_grip|(r1, r23) until near1645 timeout 2
const p1648 = [0.43, -0.17, 0.11]  # a target
objective near1649 = phi_p^sigma_p(r1)(p1648)
def pi_move1650|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1648) <| pi_grip|(r1, r23) until near1649 timeout 2
const p1652 = [0.40, -0.18, 0.12]  # a target
objective near1653 = phi_p^sigma_p(r1)(p1652)
def pi_move1654|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1652) <| pi_grip|(r1, r23) until near1653 timeout 2
const p1656 = [0.44, -0.19, 0.10]  # a target
objective near1657 = phi_p^sigma_p(r1)(p1656)
def pi_move1658|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1656) <| pi_grip|(r1, r23) until near1657 timeout 2
const p1660 = [0.41, -0.20, 0.11]  # a target
objective near1661 = phi_p^sigma_p(r1)(p1660)
def pi_move1662|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1660) <| pi_grip|(r1, r23) until near1661 timeout 2
const p1664 = [0.45, -0.16, 0.12]  # a target
objective near1665 = phi_p^sigma_p(r1)(p1664)
def pi_move1666|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1664) <| pi_grip|(r1, r23) until near1665 timeout 2
const p1668 = [0.42, -0.17, 0.10]  # a target
objective near1669 = phi_p^sigma_p(r1)(p1668)
def pi_move1670|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1668) <| pi_grip|(r1, r23) until near1669 timeout 2
const p1672 = [0.46, -0.18, 0.11]  # a target
objective near1673 = phi_p^sigma_p(r1)(p1672)
def pi_move1674|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1672) <| pi_grip|(r1, r23) until near1673 timeout 2
const p1676 = [0.43, -0.19, 0.12]  # a target
objective near1677 = phi_p^sigma_p(r1)(p1676)
def pi_move1678|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1676) <| pi_grip|(r1, r23) until near1677 timeout 2
const p1680 = [0.40, -0.20, 0.10]  # a target
objective near1681 = phi_p^sigma_p(r1)(p1680)
def pi_move1682|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1680) <| pi_grip|(r1, r23) until near1681 timeout 2
const p1684 = [0.44, -0.16, 0.11]  # a target
objective near1685 = phi_p^sigma_p(r1)(p1684)
def pi_move1686|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1684) <| pi_grip|(r1, r23) until near1685 timeout 2
const p1688 = [0.41, -0.17, 0.12]  # a target
objective near1689 = phi_p^sigma_p(r1)(p1688)
def pi_move1690|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1688) <| pi_grip|(r1, r23) until near1689 timeout 2
const p1692 = [0.45, -0.18, 0.10]  # a target
objective near1693 = phi_p^sigma_p(r1)(p1692)
def pi_move1694|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1692) <| pi_grip|(r1, r23) until near1693 timeout 2
const p1696 = [0.42, -0.19, 0.11]  # a target
objective near1697 = phi_p^sigma_p(r1)(p1696)
def pi_move1698|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1696) <| pi_grip|(r1, r23) until near1697 timeout 2
const p1700 = [0.46, -0.20, 0.12]  # a target
objective near1701 = phi_p^sigma_p(r1)(p1700)
def pi_move1702|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1700) <| pi_grip|(r1, r23) until near1701 timeout 2
const p1704 = [0.43, -0.16, 0.10]  # a target
objective near1705 = phi_p^sigma_p(r1)(p1704)
def pi_move1706|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1704) <| pi_grip|(r1, r23) until near1705 timeout 2
const p1708 = [0.40, -0.17, 0.11]  # a target
objective near1709 = phi_p^sigma_p(r1)(p1708)
def pi_move1710|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1708) <| pi_grip|(r1, r23) until near1709 timeout 2
const p1712 = [0.44, -0.18, 0.12]  # a target
objective near1713 = phi_p^sigma_p(r1)(p1712)
def pi_move1714|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1712) <| pi_grip|(r1, r23) until near1713 timeout 2
const p1716 = [0.41, -0.19, 0.10]  # a target
objective near1717 = phi_p^sigma_p(r1)(p1716)
def pi_move1718|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1716) <| pi_grip|(r1, r23) until near1717 timeout 2
const p1720 = [0.45, -0.20, 0.11]  # a target
objective near1721 = phi_p^sigma_p(r1)(p1720)
def pi_move1722|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1720) <| pi_grip|(r1, r23) until near1721 timeout 2
const p1724 = [0.42, -0.16, 0.12]  # a target
objective near1725 = phi_p^sigma_p(r1)(p1724)
def pi_move1726|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1724) <| pi_grip|(r1, r23) until near1725 timeout 2
const p1728 = [0.46, -0.17, 0.10]  # a target
objective near1729 = phi_p^sigma_p(r1)(p1728)
def pi_move1730|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1728) <| pi_grip|(r1, r23) until near1729 timeout 2
const p1732 = [0.43, -0.18, 0.11]  # a target
objective near1733 = phi_p^sigma_p(r1)(p1732)
def pi_move1734|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1732) <| pi_grip|(r1, r23) until near1733 timeout 2
const p1736 = [0.40, -0.19, 0.12]  # a target
objective near1737 = phi_p^sigma_p(r1)(p1736)
def pi_move1738|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1736) <| pi_grip|(r1, r23) until near1737 timeout 2
const p1740 = [0.44, -0.20, 0.10]  # a target
objective near1741 = phi_p^sigma_p(r1)(p1740)
def pi_move1742|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1740) <| pi_grip|(r1, r23) until near1741 timeout 2
const p1744 = [0.41, -0.16, 0.11]  # a target
objective near1745 = phi_p^sigma_p(r1)(p1744)
def pi_move1746|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1744) <| pi_grip|(r1, r23) until near1745 timeout 2
const p1748 = [0.45, -0.17, 0.12]  # a target
objective near1749 = phi_p^sigma_p(r1)(p1748)
def pi_move1750|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1748) <| pi_grip|(r1, r23) until near1749 timeout 2
const p1752 = [0.42, -0.18, 0.10]  # a target
objective near1753 = phi_p^sigma_p(r1)(p1752)
def pi_move1754|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1752) <| pi_grip|(r1, r23) until near1753 timeout 2
const p1756 = [0.46, -0.19, 0.11]  # a target
objective near1757 = phi_p^sigma_p(r1)(p1756)
def pi_move1758|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1756) <| pi_grip|(r1, r23) until near1757 timeout 2
const p1760 = [0.43, -0.20, 0.12]  # a target
objective near1761 = phi_p^sigma_p(r1)(p1760)
def pi_move1762|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1760) <| pi_grip|(r1, r23) until near1761 timeout 2
const p1764 = [0.40, -0.16, 0.10]  # a target
objective near1765 = phi_p^sigma_p(r1)(p1764)
def pi_move1766|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1764) <| pi_grip|(r1, r23) until near1765 timeout 2
const p1768 = [0.44, -0.17, 0.11]  # a target
objective near1769 = phi_p^sigma_p(r1)(p1768)
def pi_move1770|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1768) <| pi_grip|(r1, r23) until near1769 timeout 2
const p1772 = [0.41, -0.18, 0.12]  # a target
objective near1773 = phi_p^sigma_p(r1)(p1772)
def pi_move1774|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1772) <| pi_grip|(r1, r23) until near1773 timeout 2
const p1776 = [0.45, -0.19, 0.10]  # a target
objective near1777 = phi_p^sigma_p(r1)(p1776)
def pi_move1778|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1776) <| pi_grip|(r1, r23) until near1777 timeout 2
const p1780 = [0.42, -0.20, 0.11]  # a target
objective near1781 = phi_p^sigma_p(r1)(p1780)
def pi_move1782|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1780) <| pi_grip|(r1, r23) until near1781 timeout 2
const p1784 = [0.46, -0.16, 0.12]  # a target
objective near1785 = phi_p^sigma_p(r1)(p1784)
def pi_move1786|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1784) <| pi_grip|(r1, r23) until near1785 timeout 2
const p1788 = [0.43, -0.17, 0.10]  # a target
objective near1789 = phi_p^sigma_p(r1)(p1788)
def pi_move1790|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1788) <| pi_grip|(r1, r23) until near1789 timeout 2
const p1792 = [0.40, -0.18, 0.11]  # a target
objective near1793 = phi_p^sigma_p(r1)(p1792)
def pi_move1794|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1792) <| pi_grip|(r1, r23) until near1793 timeout 2
const p1796 = [0.44, -0.19, 0.12]  # a target
objective near1797 = phi_p^sigma_p(r1)(p1796)
def pi_move1798|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1796) <| pi_grip|(r1, r23) until near1797 timeout 2
const p1800 = [0.41, -0.20, 0.10]  # a target
objective near1801 = phi_p^sigma_p(r1)(p1800)
def pi_move1802|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1800) <| pi_grip|(r1, r23) until near1801 timeout 2
const p1804 = [0.45, -0.16, 0.11]  # a target
objective near1805 = phi_p^sigma_p(r1)(p1804)
def pi_move1806|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1804) <| pi_grip|(r1, r23) until near1805 timeout 2
const p1808 = [0.42, -0.17, 0.12]  # a target
objective near1809 = phi_p^sigma_p(r1)(p1808)
def pi_move1810|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1808) <| pi_grip|(r1, r23) until near1809 timeout 2
const p1812 = [0.46, -0.18, 0.10]  # a target
objective near1813 = phi_p^sigma_p(r1)(p1812)
def pi_move1814|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1812) <| pi_grip|(r1, r23) until near1813 timeout 2
const p1816 = [0.43, -0.19, 0.11]  # a target
objective near1817 = phi_p^sigma_p(r1)(p1816)
def pi_move1818|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1816) <| pi_grip|(r1, r23) until near1817 timeout 2
const p1820 = [0.40, -0.20, 0.12]  # a target
objective near1821 = phi_p^sigma_p(r1)(p1820)
def pi_move1822|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1820) <| pi_grip|(r1, r23) until near1821 timeout 2
const p1824 = [0.44, -0.16, 0.10]  # a target
objective near1825 = phi_p^sigma_p(r1)(p1824)
def pi_move1826|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1824) <| pi_grip|(r1, r23) until near1825 timeout 2
const p1828 = [0.41, -0.17, 0.11]  # a target
objective near1829 = phi_p^sigma_p(r1)(p1828)
def pi_move1830|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1828) <| pi_grip|(r1, r23) until near1829 timeout 2
const p1832 = [0.45, -0.18, 0.12]  # a target
objective near1833 = phi_p^sigma_p(r1)(p1832)
def pi_move1834|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1832) <| pi_grip|(r1, r23) until near1833 timeout 2
const p1836 = [0.42, -0.19, 0.10]  # a target
objective near1837 = phi_p^sigma_p(r1)(p1836)
def pi_move1838|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1836) <| pi_grip|(r1, r23) until near1837 timeout 2
const p1840 = [0.46, -0.20, 0.11]  # a target
objective near1841 = phi_p^sigma_p(r1)(p1840)
def pi_move1842|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1840) <| pi_grip|(r1, r23) until near1841 timeout 2
const p1844 = [0.43, -0.16, 0.12]  # a target
objective near1845 = phi_p^sigma_p(r1)(p1844)
def pi_move1846|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1844) <| pi_grip|(r1, r23) until near1845 timeout 2
const p1848 = [0.40, -0.17, 0.10]  # a target
objective near1849 = phi_p^sigma_p(r1)(p1848)
def pi_move1850|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1848) <| pi_grip|(r1, r23) until near1849 timeout 2
const p1852 = [0.44, -0.18, 0.11]  # a target
objective near1853 = phi_p^sigma_p(r1)(p1852)
def pi_move1854|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1852) <| pi_grip|(r1, r23) until near1853 timeout 2
const p1856 = [0.41, -0.19, 0.12]  # a target
objective near1857 = phi_p^sigma_p(r1)(p1856)
def pi_move1858|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1856) <| pi_grip|(r1, r23) until near1857 timeout 2
const p1860 = [0.45, -0.20, 0.10]  # a target
objective near1861 = phi_p^sigma_p(r1)(p1860)
def pi_move1862|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1860) <| pi_grip|(r1, r23) until near1861 timeout 2
const p1864 = [0.42, -0.16, 0.11]  # a target
objective near1865 = phi_p^sigma_p(r1)(p1864)
def pi_move1866|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1864) <| pi_grip|(r1, r23) until near1865 timeout 2
const p1868 = [0.46, -0.17, 0.12]  # a target
objective near1869 = phi_p^sigma_p(r1)(p1868)
def pi_move1870|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1868) <| pi_grip|(r1, r23) until near1869 timeout 2
const p1872 = [0.43, -0.18, 0.10]  # a target
objective near1873 = phi_p^sigma_p(r1)(p1872)
def pi_move1874|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1872) <| pi_grip|(r1, r23) until near1873 timeout 2
const p1876 = [0.40, -0.19, 0.11]  # a target
objective near1877 = phi_p^sigma_p(r1)(p1876)
def pi_move1878|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1876) <| pi_grip|(r1, r23) until near1877 timeout 2
const p1880 = [0.44, -0.20, 0.12]  # a target
objective near1881 = phi_p^sigma_p(r1)(p1880)
def pi_move1882|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1880) <| pi_grip|(r1, r23) until near1881 timeout 2
const p1884 = [0.41, -0.16, 0.10]  # a target
objective near1885 = phi_p^sigma_p(r1)(p1884)
def pi_move1886|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1884) <| pi_grip|(r1, r23) until near1885 timeout 2
const p1888 = [0.45, -0.17, 0.11]  # a target
objective near1889 = phi_p^sigma_p(r1)(p1888)
def pi_move1890|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1888) <| pi_grip|(r1, r23) until near1889 timeout 2
const p1892 = [0.42, -0.18, 0.12]  # a target
objective near1893 = phi_p^sigma_p(r1)(p1892)
def pi_move1894|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1892) <| pi_grip|(r1, r23) until near1893 timeout 2
const p1896 = [0.46, -0.19, 0.10]  # a target
objective near1897 = phi_p^sigma_p(r1)(p1896)
def pi_move1898|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1896) <| pi_grip|(r1, r23) until near1897 timeout 2
const p1900 = [0.43, -0.20, 0.11]  # a target
objective near1901 = phi_p^sigma_p(r1)(p1900)
def pi_move1902|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1900) <| pi_grip|(r1, r23) until near1901 timeout 2
const p1904 = [0.40, -0.16, 0.12]  # a target
objective near1905 = phi_p^sigma_p(r1)(p1904)
def pi_move1906|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1904) <| pi_grip|(r1, r23) until near1905 timeout 2
const p1908 = [0.44, -0.17, 0.10]  # a target
objective near1909 = phi_p^sigma_p(r1)(p1908)
def pi_move1910|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1908) <| pi_grip|(r1, r23) until near1909 timeout 2
const p1912 = [0.41, -0.18, 0.11]  # a target
objective near1913 = phi_p^sigma_p(r1)(p1912)
def pi_move1914|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1912) <| pi_grip|(r1, r23) until near1913 timeout 2
const p1916 = [0.45, -0.19, 0.12]  # a target
objective near1917 = phi_p^sigma_p(r1)(p1916)
def pi_move1918|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1916) <| pi_grip|(r1, r23) until near1917 timeout 2
const p1920 = [0.42, -0.20, 0.10]  # a target
objective near1921 = phi_p^sigma_p(r1)(p1920)
def pi_move1922|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1920) <| pi_grip|(r1, r23) until near1921 timeout 2
const p1924 = [0.46, -0.16, 0.11]  # a target
objective near1925 = phi_p^sigma_p(r1)(p1924)
def pi_move1926|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1924) <| pi_grip|(r1, r23) until near1925 timeout 2
const p1928 = [0.43, -0.17, 0.12]  # a target
objective near1929 = phi_p^sigma_p(r1)(p1928)
def pi_move1930|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1928) <| pi_grip|(r1, r23) until near1929 timeout 2
const p1932 = [0.40, -0.18, 0.10]  # a target
objective near1933 = phi_p^sigma_p(r1)(p1932)
def pi_move1934|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1932) <| pi_grip|(r1, r23) until near1933 timeout 2
const p1936 = [0.44, -0.19, 0.11]  # a target
objective near1937 = phi_p^sigma_p(r1)(p1936)
def pi_move1938|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1936) <| pi_grip|(r1, r23) until near1937 timeout 2
const p1940 = [0.41, -0.20, 0.12]  # a target
objective near1941 = phi_p^sigma_p(r1)(p1940)
def pi_move1942|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1940) <| pi_grip|(r1, r23) until near1941 timeout 2
const p1944 = [0.45, -0.16, 0.10]  # a target
objective near1945 = phi_p^sigma_p(r1)(p1944)
def pi_move1946|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1944) <| pi_grip|(r1, r23) until near1945 timeout 2
const p1948 = [0.42, -0.17, 0.11]  # a target
objective near1949 = phi_p^sigma_p(r1)(p1948)
def pi_move1950|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1948) <| pi_grip|(r1, r23) until near1949 timeout 2
const p1952 = [0.46, -0.18, 0.12]  # a target
objective near1953 = phi_p^sigma_p(r1)(p1952)
def pi_move1954|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1952) <| pi_grip|(r1, r23) until near1953 timeout 2
const p1956 = [0.43, -0.19, 0.10]  # a target
objective near1957 = phi_p^sigma_p(r1)(p1956)
def pi_move1958|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1956) <| pi_grip|(r1, r23) until near1957 timeout 2
const p1960 = [0.40, -0.20, 0.11]  # a target
objective near1961 = phi_p^sigma_p(r1)(p1960)
def pi_move1962|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1960) <| pi_grip|(r1, r23) until near1961 timeout 2
const p1964 = [0.44, -0.16, 0.12]  # a target
objective near1965 = phi_p^sigma_p(r1)(p1964)
def pi_move1966|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1964) <| pi_grip|(r1, r23) until near1965 timeout 2
const p1968 = [0.41, -0.17, 0.10]  # a target
objective near1969 = phi_p^sigma_p(r1)(p1968)
def pi_move1970|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1968) <| pi_grip|(r1, r23) until near1969 timeout 2
const p1972 = [0.45, -0.18, 0.11]  # a target
objective near1973 = phi_p^sigma_p(r1)(p1972)
def pi_move1974|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1972) <| pi_grip|(r1, r23) until near1973 timeout 2
const p1976 = [0.42, -0.19, 0.12]  # a target
objective near1977 = phi_p^sigma_p(r1)(p1976)
def pi_move1978|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1976) <| pi_grip|(r1, r23) until near1977 timeout 2
const p1980 = [0.46, -0.20, 0.10]  # a target
objective near1981 = phi_p^sigma_p(r1)(p1980)
def pi_move1982|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1980) <| pi_grip|(r1, r23) until near1981 timeout 2
const p1984 = [0.43, -0.16, 0.11]  # a target
objective near1985 = phi_p^sigma_p(r1)(p1984)
def pi_move1986|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1984) <| pi_grip|(r1, r23) until near1985 timeout 2
const p1988 = [0.40, -0.17, 0.12]  # a target
objective near1989 = phi_p^sigma_p(r1)(p1988)
def pi_move1990|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
run phi_p|tau_p(r1)^sigma_p(r1)(p1988) <| pi_grip|(r1, r23) until near1989 timeout 2
const p1992 = [0.44, -0.18, 0.10]  # a target
objective near1993 = phi_p^sigma_p(r1)(p1992)
def pi_move1994|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| pi_gf|(r1, r23)
