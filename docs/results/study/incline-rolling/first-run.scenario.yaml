name: incline_tilting
seed: 1
time:
  duration_s: 10.300000000000001
  time_step_s: 2.5000000000000002e-06
  rayleigh_fraction: 0.10000000000000001
  force_time_step: false
gravity_m_s2: [0, 0, -9.8100000000000005]
materials:
  - name: steel
    density_kg_m3: 7850
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 79000000000
  - name: glume
    density_kg_m3: 1097.5625983049611
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 10000000
interactions:
  - materials: [glume, steel]
    restitution: 0.48682350717160472
    static_friction: 0.63060465376039798
    rolling_friction: 0.029999999999999999
  - materials: [glume, glume]
    restitution: 0.23200000000000001
    static_friction: 0.96599999999999997
    rolling_friction: 0.058999999999999997
  - materials: [steel, steel]
    restitution: 0.5
    static_friction: 0.29999999999999999
    rolling_friction: 0
contact:
  rolling_model: standard
  rolling_damping_ratio: 0.29999999999999999
  member_damping: shared
neighbour:
  skin_m: 0
  prune_fraction: 0.25
walls:
  - name: plate
    type: mesh
    material: steel
    primitive:
      shape: plate
      centre_m: [0, 0, 0]
      normal: [0, 0, 1]
      length_direction: [1, 0, 0]
      length_m: 0.20000000000000001
      width_m: 0.20000000000000001
    motion:
      - type: rotation
        axis_point_m: [0.10000000000000001, 0, 0]
        axis: [0, 1, 0]
        angular_velocity_rad_s: 0.034906585039886591
        start_s: 0.29999999999999999
        stop_s: 10.300000000000001
    surface_velocity_m_s: [0, 0, 0]
particles:
  - name: specimens
    material: glume
    fill: list
    velocity_m_s: [0, 0, 0]
    angular_velocity_rad_s: [0, 0, 0]
    spheres:
      - position_m: [0.00012850030080280747, -0.0025285912481319379, 0.0021664292174338935]
        radius_m: 0.00088234675035599164
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [9.199202974826697e-05, -0.001810192193050033, 0.0021642216789908458]
        radius_m: 0.001113814216932513
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [5.5483758693741916e-05, -0.0010917931379681516, 0.0021620141405477981]
        radius_m: 0.0012446500464335711
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.8975487639218431e-05, -0.00037339408288626869, 0.0021598066021047504]
        radius_m: 0.001305343961602092
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-1.7532783415324262e-05, 0.00034500497219563432, 0.0021575990636617031]
        radius_m: 0.001305343961602091
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-5.4041054469847564e-05, 0.0010634040272775173, 0.0021553915252186555]
        radius_m: 0.0012446500464335713
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-9.0549325524372435e-05, 0.001781803082359399, 0.0021531839867756073]
        radius_m: 0.0011138142169325126
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0001270575965789158, 0.0025002021374413014, 0.0021509764483325601]
        radius_m: 0.00088234675035599088
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019021458850721482, 2.9529753426519423e-05, 0.0022207540474068715]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [2.3665116431339069e-05, -0.0048848617671875018, 0.0021558302136874138]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00047635265260037791, 0.0048312585270768758, 0.0021231968137298838]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00011353987649409312, -0.0021811237135257733, 0.00047335831033650986]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00033382554690263375, 0.0021595196387704158, 0.00046770613837223427]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00011002466886240649, -0.0022443628168710658, 0.0038431296146119454]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00033818221278467001, 0.0022143206527812024, 0.0038270396639457898]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013412746301465807, -0.0030937443283520255, 0.0022682869615432756]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016096561765391749, 0.0030633860039885074, 0.0020839562415750209]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00058835667467718191, -4.9862727065803659e-05, 0.0039647545260892043]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00063326164058841031, -7.8549943545530915e-05, 0.00036858406403494459]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015954463171914709, 0.0015951884150975501, 0.001208790105735145]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015948216061546529, -0.0015209438540042133, 0.0028810438351466522]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016689083062403089, 0.0012914878901612763, 0.0030246552294158286]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015202542050379987, -0.0015772220171506454, 0.0013115363094255226]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00015864693067346662, -0.0037373864465927538, 0.00097717045436484791]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00011000033975620211, -0.0038083946716991396, 0.0033371488859137537]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00041488794875633447, 0.0037537863977571669, 0.003334911289098011]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0004143145319848134, 0.0037020784417832117, 0.00093890813196877989]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012553060402377772, 0.0027055315940105458, 0.0032476937838738611]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010689932902922319, -0.0026135045685631319, 0.0032598982227501714]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010842118544186403, -0.0027071070341051287, 0.001127477412439903]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012655473514051295, 0.0026423654760725644, 0.0010455974270869046]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00085382851190211808, -0.0041257282341017687, 0.0021707928823296169]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012302470339338471, 0.0039588220542740738, 0.002481961668904856]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015237133446741097, 2.360360179309135e-05, 0.0032967964808717858]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00059392284830650998, -0.0012941024681460502, 0.0038771097590843033]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00089560964065499825, 0.0010870998264107324, 0.000509999852343632]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015866872040815638, 8.2900421338754328e-05, 0.0011058637585732683]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00077128645854730011, 0.0011964376454865809, 0.0038502225013459027]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00085255204719304322, -0.0011755387778643077, 0.00055150669338463964]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018555434247844143, 0.0016565560175026656, 0.0022687428600832887]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015920852670145294, -0.0022297516009174225, 0.0023247838677308533]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019073707264248316, 0.00087260626359727113, 0.0021019504488918937]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018087640024826936, -0.0010526913986141249, 0.0020324955553575772]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011063558817056762, 0.0037286933528935477, 0.001369734523397836]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014278741669133644, -0.00087110386683498413, 0.00099621203161776267]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014353512581649977, -0.00082991757678228752, 0.0033224530087636178]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010077601568481188, -0.00356418127740863, 0.0015641518374749407]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00037225996893072916, -0.0044596893259719484, 0.001610105898051383]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011304931782913118, 0.001917594011987038, 0.0035507092833890318]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.9315207707998479e-06, -0.004481658073380493, 0.0029226424380014507]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00045156398430010799, 0.0044316559953393253, 0.0013960869872346603]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-7.896939607020644e-05, -0.0029704049908877914, 0.00066629670170268536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00045048266845579808, 0.0044556544136157977, 0.002876950510674122]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010172846801954469, -0.003405796779578136, 0.0028911670769501616]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00058891612502827168, 0.0029300081902301498, 0.00070515899393276075]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-7.5349773044150801e-05, -0.0030061490879295916, 0.0036561481529188483]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00025743505931367515, 0.00063678186299603022, 0.00028792005248603775]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00037691777977138423, 0.0029869940007723477, 0.0036311606142077806]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00086681302206516114, -0.0019245160611632188, 0.0036331270787040124]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00095007954996456016, -0.0019330223091815228, 0.00075319205812742168]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00019371285043488985, -0.0006302205064556873, 0.00028835694938637055]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011164659004189556, 0.0035008971040829612, 0.0030538719991601068]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010949294979921082, 0.0018903834373154983, 0.00072580530217528018]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00160991716979565, 0.0021159971159854804, 0.002943415240918356]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00019580804441445327, -0.00066074557074712384, 0.0040303274688730586]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017751040001715355, -0.00047102534059445007, 0.0015582939930805018]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017965011804994327, -0.00052149920707257927, 0.0026787010470651863]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016975479316610823, 0.0023191101746118481, 0.0016594405213295927]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014731268352191852, -0.0023432423737093189, 0.0027297206865147887]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014502098083431299, -0.0025326984791716771, 0.0016885232337355942]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013494390416744419, 0.00073711276390169835, 0.0034953500745507245]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017766251948005708, 0.00056579349736131076, 0.0028608274892290785]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00015238996930110412, -0.0014158924146696953, 0.00035445078390351878]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00025596746518319704, 0.00060791192042250323, 0.0040276103928755264]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00030479021405714537, 0.0013368232490989574, 0.00034572040757705706]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017415737228326073, 0.0008015151731881094, 0.0013804806994089465]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00020137842656936896, -0.0014670310378566997, 0.0039574527651064714]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00029758254614487586, 0.0014138880774681266, 0.0039568400610998124]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010092158346787792, 0.00040144569709969205, 0.00054438935109242244]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014397965308766824, 0.00081533831148543866, 0.00091642503248535491]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00099393205039939136, 0.00046964173653827793, 0.0037786047131864158]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010919470719732557, 0.0033295366853716259, 0.0011360106989946872]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00057415908000295812, -0.0040351552032902556, 0.0029531826013844634]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00077274595914203861, -0.0032557063857907602, 0.0032598700759645621]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00094290758521570987, -0.00036163195639016927, 0.003794989242327935]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00077465408318351243, -0.0031617083483583296, 0.0010315955282039554]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00091175704086176343, 0.0044857573030091837, 0.001937260809801103]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00035651852711008865, -0.0046509131906394708, 0.002416538402130726]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00049380099764921419, -0.0025267870486187548, 0.00064994131219389011]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00050909100731814157, -0.0025891209952322914, 0.0036573879183017305]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00092131406664748713, -0.00075162570883930779, 0.0005417940441433068]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015259158873223895, 0.0030454116439711568, 0.0016417974022172471]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015484659238279733, 0.0028236801196153778, 0.0027556202302611967]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013472833526300633, -0.0013300549171797282, 0.00098723375994113705]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014867081294676974, 0.0034469517839642674, 0.0022852350459921802]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012532492089514828, -0.0015250252067909289, 0.0033992534565939932]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012587629656596779, -0.0030630240977839859, 0.0026941821104729913]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00069814132137244818, 0.0024085409020369783, 0.0036928006687541341]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018772319971418442, 0.0001904011269628034, 0.0018148184450987449]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014413765507061466, -0.0020023308570812281, 0.0013360419528617743]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001651750873456368, 0.0019767516783185091, 0.0014022794061468165]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00186810769149639, 0.0014025409820112031, 0.0019379807244972441]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016839459136907798, -0.0010932814540765277, 0.0028275499105382485]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011790977234730285, -0.0034996241041638375, 0.002050401244158815]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001335083304173965, -0.00011235154820871983, 0.000810900993531068]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001805329702260621, 0.0014693731889330755, 0.0026549622367797177]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012464567150319036, -0.00012969851676805121, 0.0035883575416331263]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00089012547713805668, 0.0025819537824106182, 0.00074143116001806203]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016958091992635871, -0.0013676971847842081, 0.0016512733634848702]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017035009546924283, -0.0016033760187518507, 0.0024683234280187343]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00070254640986808247, -0.0042250832080611943, 0.0017738736022507996]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-1.628271847067147e-05, -0.0040918922478378984, 0.0011362137994933711]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014345270026919054, -0.002715697886843138, 0.0024931449738548137]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017513936383874997, -0.00093552368541846077, 0.0016333435679721682]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00074959606619505893, 0.0031136478522844745, 0.0034763609080074413]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012648355385390248, -0.0028604604756523508, 0.0014834378031292484]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0006844750573751742, -0.0016812336490477705, 0.00054454482011533209]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013520291369431634, 0.0015235800417975876, 0.003420431267416312]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017066209169755197, 0.0023610939202066898, 0.0025882054528746229]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00077505486192165185, 0.0038754721397174056, 0.0031290281893279971]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010967668955059124, 0.0040914369257044501, 0.0016735722276249613]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.3736275013725936e-05, -0.0047333824995520286, 0.001704239300821381]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016553027332795779, 0.0008659426810048291, 0.0030947910739133489]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00065460976810156023, 0.0015971630901640997, 0.00385041016847169]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00072498466507971333, 0.0018077018291667616, 0.00051311017517073512]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014808042473595355, 0.0034004658031144834, 0.0018721588560532401]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00021336593950729071, -0.00021143519602962607, 0.00027379064598839829]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00054098887563205726, -0.0017240854961974802, 0.0038338428477999167]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00082334479800814616, 0.0040328423164636374, 0.0012988053888785167]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019128016191596348, 0.00044734250872228325, 0.0021528695075879144]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001802173668844348, 0.0019430314347492611, 0.0018596553082391703]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015585835877439168, -0.00034959682270002223, 0.0011002708713515037]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00075577398132044954, -0.0039094337686305684, 0.0014827230735595929]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012875697895622033, -0.0022860845320872604, 0.0031207395632252212]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018758736846718931, -0.00038596677150639215, 0.0022815796361273619]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013364149981116152, 0.0015515912040368297, 0.00087681839574585115]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00071840438551874514, -0.0036527809494906385, 0.0030895189049737082]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00062159519768859397, 0.00033441382684155398, 0.00036223405313056539]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00061061139246697911, -0.0044508132882052943, 0.0021407702517469976]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00043348625622090979, 0.0040773896562961657, 0.0011374639980806672]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001837788056287261, -0.00011498098872879552, 0.0026275213653660905]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014561420504736308, -0.00040867440402360931, 0.0033507410271574343]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014361371090955784, 0.001889391105833639, 0.0032638679738570299]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013579277442926408, 0.0022855078457402209, 0.0032618124831689244]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010041615671955444, 0.0043154796635318108, 0.0024901857580937109]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017680036412997049, 0.0018956174322084316, 0.0026257542955463258]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00052547896334496132, -0.0021603701908911215, 0.003756025983976488]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015841500991617165, -0.0011493666836024481, 0.0012941820511391307]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00089170911889010238, -0.0038152307670283091, 0.0027334609104773138]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013661385399411799, 0.0031843144657789551, 0.0028997010129903672]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00017229882245829687, -0.0010715653107413196, 0.0040036738848622392]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015853286859210762, -0.0021880750035498998, 0.0018776442023006152]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00039371820874297461, 0.0033101404863777046, 0.00077816179929203087]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.6769618517365907e-05, -0.0047669216100456662, 0.0025841079365615904]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00056024965017514579, 0.0046754913410699374, 0.0017369285230742196]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00046635996921544983, 0.0047186595810259323, 0.0025534468258604707]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00043372551711632202, 0.0041255920496029641, 0.0031288433586609335]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00090303221307319321, -0.00099049408147804411, 0.003765382537079363]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00055645806975050238, -0.00089907970506967886, 0.00038939647366837251]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014791140067908445, -0.0012309960428291617, 0.0031834062473292428]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018137716751186865, 0.0010401398281897237, 0.0027214318399614206]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00023396635552930007, 0.00019326990891768345, 0.0040429919142712439]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00047567119978154558, 0.0025453261731291873, 0.00057423698776743566]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00081172688880387883, 0.0036608064717588251, 0.0010774123614871334]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012706923902483225, -0.0017585680636785965, 0.0010046901108132274]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00027573190193169419, 0.0010141701177959425, 0.0039990658904379868]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00021480688643394106, -0.00022252250576389548, 0.0040442074683392868]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011763047528489468, -0.0034295729047512896, 0.0024868021012631422]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013068038092650433, 0.0037406891613404234, 0.0017289129641698728]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010079289278628692, 0.0029502811557344895, 0.00092128038914539257]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-5.1481420262394496e-05, -0.0034244647614137583, 0.0035158664370769843]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-5.371408821361627e-05, -0.0033613748193465527, 0.00079543470912467741]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00019030669005077266, -0.0041579553407983484, 0.0031108086575087528]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010666202343466364, -0.0030091983921461622, 0.0030771922273122453]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-9.4526595310988191e-05, -0.0025807100634648878, 0.00056066005369937843]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015963330174750461, -0.0019506646806479366, 0.0026395528986456166]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00035866249880211256, 0.0026103712799245707, 0.0037366281298278872]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00031578970497209168, -0.0046963504993121231, 0.0019753053191195373]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010429265071288838, -0.0015086522549370481, 0.00073131500785807439]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0008585231491510558, -0.0023515561242530283, 0.0007983101018301476]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012222564279860361, -0.0032328022458370108, 0.0017216296382038035]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00085808953095151119, -0.002350941288619993, 0.0035315210477678493]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00049106097036207929, 0.00099081081102835662, 0.00035124864715742549]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011873731714570044, -0.0019423690094685429, 0.0033623480979136831]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010822819652367406, 0.0038747911549745686, 0.0028522404731455508]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00017311004618182125, -0.0010308344084107495, 0.00031552352251368516]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00091053192820923431, 0.0027344360440640456, 0.0035096307735307183]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013443551227692054, 0.00032815630948796685, 0.00080614215381446586]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0003990240740860718, 0.0033635376352070725, 0.0035013288461995858]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013070228456510265, 0.00030360496531900888, 0.0035447689571836897]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011802250136344111, 0.002273680416385157, 0.00086702229917395694]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00054649068139614562, -0.00087907386083113366, 0.0039375001419049097]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00023649562127386295, 0.00020922565961673789, 0.00027372495787139216]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018696213569442614, -0.0002220282987197444, 0.001877209496210475]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00075146714090514163, 0.0019953057377259473, 0.0037532697793800709]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00045592240385687805, -0.0030261309559919273, 0.00078821144891197555]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-9.1205650394953028e-05, -0.0026280379458100576, 0.0037588226458008713]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001322421719207546, -0.0024186023458223683, 0.0013238233254944738]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015936911919817965, 0.00050362078342322243, 0.0011066044008807567]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010141362497505025, 0.0014919846885748916, 0.00061583501751503772]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00078954552891516623, 0.0046195931215222853, 0.0023103641252845732]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001754584468664739, 0.0024118361967345302, 0.0020841624670505628]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010134840921573343, 0.00085746167820760564, 0.0037512607601233872]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011386426843462722, 0.00076371392663075754, 0.00064036648552976728]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016510614276904849, -0.00070385899377299643, 0.0030069878911364581]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00056702544705145637, -0.0021038276274271493, 0.00057658421744973096]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015359999612162771, 0.002661099427220045, 0.0014332119197259089]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001853088367532729, 0.0010379332284318448, 0.0017313954037998223]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010440359126328827, -0.003197452736013994, 0.001336991247370938]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015750355978345393, 0.0004584501143060715, 0.0032354594120058691]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018457677999772762, -0.00064529865445376374, 0.0019437470968951013]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00058265726920980385, -0.00048694533235483156, 0.00036748611912652981]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00095003935799850287, 6.8744565284231362e-05, 0.0038057216227202892]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00095247391521640051, -0.00035318332374697131, 0.00052910135178986474]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011656771259523763, -0.0010240507692283708, 0.00074856149053126124]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013872202292051653, -0.0029000529139696016, 0.0018969195925149103]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0006184591416724957, 0.00037001482837625203, 0.0039535750217312704]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00031294095871416008, 0.0017482248741312412, 0.00039746959737672156]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00056907051631351058, -0.00046593953584489641, 0.003957795103824116]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00092251422825762031, -0.0014928759736685642, 0.0036817719433462617]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016369889722711887, -0.00072273991050286074, 0.0012901303038841357]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015487746648653381, 0.0031283015239328433, 0.0025071248735120876]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012958458497310205, -0.0026841302495505962, 0.0029050829943933266]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00041079297820744939, -0.004124677588528294, 0.0013220367948076537]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013323425475944327, 0.0030012576703290768, 0.0012584845723673751]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0007650549707533071, 0.0032825026992786888, 0.00089126671343719771]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00072295819741726949, -0.0041927883700860766, 0.0025737862896330795]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0007744276263451763, -0.002847956729486273, 0.0034294325271371617]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001520156607408776, 0.0025102633611853043, 0.0029646723296615739]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010344500654900629, -0.0037928919715180835, 0.0023288428206565378]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00077359542041603637, 0.0034991163948552726, 0.003317001492262633]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015119819887146756, -0.0025628956006712228, 0.0021039128634381282]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011692584660751458, -0.00067309231141339293, 0.0036133755079716138]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017342273323771756, 0.00015688265081003966, 0.0029502692806198934]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0003971780527431436, -0.0043995740962144746, 0.0027767600803147497]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0003211283214133695, 0.0018201328753616561, 0.0038986591575976767]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014457193621159438, -0.0018970373449861207, 0.0030277255207952253]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018061229245153344, 0.002072557521474728, 0.0022668847362960088]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013352608128417728, 0.0033848612793183886, 0.0014730847219509605]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00063648407992298716, 0.00079367994968455857, 0.0039312438966354777]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00013054541501822229, -0.0018549082215232175, 0.0039113822304069866]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001830049966384938, -0.00080098892076898968, 0.0023775588526013195]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00076249123842012708, 0.0007064134319164731, 0.00042555095469597268]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0007494060034488961, -0.003561420556559277, 0.0012191962438469054]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001466439735131658, 0.0011237526693570689, 0.0033423193785828359]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011611314295053663, 0.0041776935815901316, 0.0021021893996751558]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001770796542873687, 0.00036100805650507943, 0.0014402930230312013]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00045380695688556889, -0.0031057229684325837, 0.003517578975392263]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012597241466095674, -0.00054170776530529949, 0.00077244771445587218]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011755932921060806, -0.0021748880748694989, 0.0010247726689348576]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018702236835581806, 0.00061726990974348274, 0.0017591151107953658]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010134117834110373, 0.0015429046688154359, 0.0036874737939031634]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013392512348554329, 0.0035649049131915292, 0.0026759061223803589]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00097526891153870178, -0.0038532391537731102, 0.0018709709397085677]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016651884021409834, 0.0027148599868831733, 0.0018410416150974273]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018832170343026102, 0.00071401670708180342, 0.0024818559889030196]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00075907047965582735, 0.0022092052852761383, 0.00059544108320762693]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.1619174463755005e-06, -0.0044437073027614711, 0.0013846336826769117]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00028443730542695647, -0.0018019571897755667, 0.00043201150204602817]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016850336316695529, -0.00026761192508067033, 0.0030122884329946524]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00065879904664269909, 0.0014081938936318693, 0.00043788357270605383]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0005122106055843879, -0.001319618746556347, 0.0004213818293298682]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017311618651518735, 0.0012367928103592897, 0.0014035263632006065]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017706133111225373, -6.2085344613688767e-05, 0.0014718707040809822]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014133899108126442, 0.001939407256630451, 0.0010262916315017954]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018688327118039111, 0.0002940797979092655, 0.0025545956154797598]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010542441729390446, 0.002331639923947827, 0.0035211108244830548]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012416365540178669, 0.0011574913484755124, 0.00074626687916866646]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017514620541058343, -0.0014597634600221699, 0.002064059405227392]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00043298222335857366, -0.0035104373233180441, 0.0033623482820570503]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00045021046543728392, -0.0034300502270347894, 0.00094501963659898323]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001651935950998273, 0.0016947128626178863, 0.0029801606192177161]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016268479757528182, -0.001798729345260556, 0.0016826549349788006]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00081152418407290546, 0.0042196462463405214, 0.0028641600100767399]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001678609087006391, 0.0027340381352230583, 0.0023548294394097734]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001885006842511818, 0.0012209107821760305, 0.0023276323972138174]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017728237571066963, -0.0012083698366282855, 0.0024289020620391344]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014775891841196833, 0.0023121893397085951, 0.0012037471920062169]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011774586435576921, 0.0011816376341496899, 0.0036142546846556047]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015267316851829639, 0.0011995673919681213, 0.0010521801016736441]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013562926606676554, 0.0037988140469614258, 0.0021289725403892536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00080663402448711836, 0.0043611291489512177, 0.0015609835528536176]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012111399311705154, -0.001118522231667365, 0.0035191059904514954]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010212623634858345, 2.4317969772607708e-05, 0.00055502735281016675]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017730739961494377, 0.0016144777860780568, 0.0015932106921025227]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011082536058522683, 0.0031095068619715681, 0.003242577146249548]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016801768299244124, -0.001863243065223332, 0.0021244111593187553]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00077017334011191994, -0.0027634395946188627, 0.0008690310782085407]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018893527577189036, 0.00022220965629486824, 0.0022207540474069826]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00047166478909949538, -0.0048620949033304234, 0.0021558302136874272]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-1.587533396405489e-05, 0.0048546594915468352, 0.0021231968137298976]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00033406864421460405, -0.0021583767275926212, 0.00047335831033652265]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00011318216776528122, 0.002182236092383646, 0.00046770613837224706]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00033698247676260275, -0.0022216463921759678, 0.0038431296146119575]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00011196087858373478, 0.0022371964428824528, 0.0038270396639458024]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016479961989523258, -0.0029418327843262581, 0.0022682869615433632]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012908095435431156, 0.0032107845674249069, 0.0020839562415751064]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00059038045190908518, 1.003943206849422e-05, 0.0039647545260892382]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00063796227208545774, -1.3947704933706928e-05, 0.00036858406403498189]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014255129619345939, 0.001748710332236583, 0.0012087901057352326]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017407926476554945, -0.0013514315078366999, 0.0028810438351467493]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015293844472395628, 0.0014540217046614561, 0.0030246552294159214]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016723146623784978, -0.0014149790844137709, 0.0013115363094256159]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00053671108232674312, -0.0037020490966352573, 0.00097717045436486807]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00049551364332701942, -0.0037776230991791834, 0.003337148885913771]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [3.2206485063750081e-05, 0.0037765072583448838, 0.0033349112890980249]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [3.6877970724712519e-05, 0.0037250075618456141, 0.00093890813196879312]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00097456282246919605, 0.0028188511429157103, 0.0032476937838739261]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013284327946445713, -0.0024916699409659529, 0.0032598982227502417]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001353062003588793, -0.0025832473853307997, 0.0011274774124399745]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0009911549037037652, 0.0027570486692589618, 0.0010455974270869709]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012676797677443773, -0.0040179154540460789, 0.0021707928823296785]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00082257928029881371, 0.0040631444903598702, 0.0024819616689049162]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015134706043675749, 0.0001779500392914469, 0.0032967964808718738]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00072205405886169392, -0.0012272259302545602, 0.0038771097590843424]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0007807897333924035, 0.0011722926482977123, 0.00050999985234368079]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001570108756342708, 0.00024332541323112916, 0.0011058637585733611]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00064602280609790891, 0.0012684637853258979, 0.0038502225013459443]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00096733132756553826, -0.0010830542526365557, 0.0005515066933846932]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016780488903608388, 0.0018361293968452081, 0.0022687428600833919]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018099265347027427, -0.0020568650024326333, 0.0023247838677309526]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018090829158073621, 0.0010614724598602186, 0.0021019504488920026]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0019061632667963426, -0.0008639027709909338, 0.0020324955553576857]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00072265593183676964, 0.0038216417756098686, 0.0013697345233978902]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015088270814187191, -0.0007218638526369349, 0.00099621203161784876]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015120903486561664, -0.00068013174906157009, 0.0033224530087637046]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013638909722732452, -0.0034436565054782493, 0.0015641518374750101]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00082244783643404358, -0.0043989755540360118, 0.0016101058980514179]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0009302709733252524, 0.0020223198404725829, 0.0035507092833890913]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00045241121961885295, -0.0044587651772473721, 0.0029226424380014641]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-2.6169515046804833e-08, 0.0044546026637918013, 0.0013960869872346729]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00037969048240303946, -0.0029470963867816208, 0.0006662967017026988]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-3.5347794452738647e-06, 0.0044783678269531496, 0.0028769505106741354]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013573100323173251, -0.0032851224178903999, 0.002891167076950231]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00028884947922448105, 0.0029746152987385763, 0.0007051589939327859]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00037971310237329295, -0.0029830232796687491, 0.0036561481529188613]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00019155437013487734, 0.00065959902523332289, 0.00028792005248605098]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [7.216631543796866e-05, 0.0030098159738222775, 0.0036311606142077945]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010574471903818379, -0.0018267272167618884, 0.0036331270787040692]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011411470737427148, -0.0018267484104692606, 0.00075319205812748261]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00025660414134931182, -0.00060733587892141869, 0.00028835694938638399]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00075580694926649899, 0.0035960440063524325, 0.0030538719991601623]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00089764901134584574, 0.0019916441444416434, 0.00072580530217533808]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013871117347703382, 0.0022683029171027768, 0.0029434152409184441]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00026178305168230473, -0.0006374912810173767, 0.0040303274688730708]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018137096678959917, -0.00028864567120153058, 0.001558293993080607]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00184011345492622, -0.00033669034368140165, 0.0026787010470652921]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014537002390882169, 0.0024792532337709521, 0.0016594405213296842]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017030862017821478, -0.0021818306267679796, 0.0027297206865148816]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016994935508332064, -0.0023726339256832764, 0.0016885232337356861]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012677613916586162, 0.00087011608865311186, 0.0034953500745508008]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017101144280287262, 0.00074298587302823655, 0.00286082748922918]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00029514246241203583, -0.0013931492954978315, 0.00035445078390353157]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00019302105750833342, 0.00063072903657939046, 0.0040276103928755386]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00016769812950621335, 0.0013608346009999417, 0.00034572040757707028]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016513470028002985, 0.00097393977291676602, 0.0013804806994090458]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00034906277143506294, -0.0014390582053283678, 0.003957452765106487]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00015271506638252425, 0.0014367717201692902, 0.0039568400610998254]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00096331955526665722, 0.00050168783435107435, 0.00054438935109247947]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013497231781678378, 0.00095709871738983816, 0.00091642503248543644]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0009412010652757424, 0.00056798313024404004, 0.0037786047131864726]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00074878627971391618, 0.0034230807841105081, 0.0011360106989947412]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00098026920703413395, -0.0039561608214957024, 0.0029531826013845085]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010988155601528899, -0.0031605956325703975, 0.0032598700759646163]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00097471071189852423, -0.00026418064701702268, 0.0037949892423279909]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010911847042070601, -0.0030668884182481252, 0.0010315955282040098]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00045231147735746329, 0.0045550778051003521, 0.0019372608098011425]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00082617301164546262, -0.0045908100725112347, 0.0024165384021307603]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00074741271091923584, -0.0024637098964587481, 0.00064994131219392611]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00076894311841630694, -0.0025241726688819098, 0.0036573879183017673]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00099276446515376201, -0.00065435428655062817, 0.00054179404414336275]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012093228390233587, 0.0031844135484334307, 0.0016417974022173271]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012542349676792231, 0.0029661103791043309, 0.0027556202302612791]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014751781009704245, -0.0011866204470755443, 0.00098723375994121945]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011296105195658843, 0.0035799102973813608, 0.0022852350459922561]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014013937221720237, -0.0013901190943776984, 0.0033992534565940708]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015627953242930898, -0.0029196355254897232, 0.0026941821104730737]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0004503762602504804, 0.0024669073362411803, 0.003692800668754167]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018482587174272151, 0.00037972657756926991, 0.0018148184450988538]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016369392263965951, -0.0018458941441054793, 0.0013360419528618641]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014428460709687259, 0.0021340157827913482, 0.0014022794061469075]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017162994689494079, 0.0015846967174031801, 0.0019379807244973497]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017861030780810133, -0.00091693727841546824, 0.00282754991053835]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015278012870249282, -0.0033620623937280847, 0.0020504012441588944]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013395949483011045, 2.3572737791198494e-05, 0.00081090099353114628]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016470697156596784, 0.0016448204321418845, 0.0026549622367798187]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012531835147375093, -2.6694757334229223e-06, 0.0035883575416331987]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.000623791435058152, 0.0026588894194963394, 0.00074143116001810692]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018257244287435746, -0.001188736615015245, 0.0016512733634849734]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018572687466927632, -0.0014224215137294163, 0.002468323428018838]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011272492589522887, -0.004132094950658631, 0.001773873602250853]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00043101870281309106, -0.0040691608683688027, 0.0011362137994933843]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017024432971734843, -0.0025562804138003145, 0.0024931449738549057]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018372104647607055, -0.00075315466589044567, 0.0016333435679722736]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00043008496246112909, 0.0031735979795116942, 0.0034763609080074752]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015483015126241408, -0.0027174998616998256, 0.0014834378031293304]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00085138558869731656, -0.0016031828548935436, 0.00054454482011537676]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011906091977254066, 0.0016527942005009895, 0.0034204312674163875]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014584703357335984, 0.0025219404699742933, 0.0025882054528747153]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00037818186251909266, 0.0039340783957085464, 0.0031290281893280314]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00067634283609051629, 0.0041815444644499669, 0.0016735722276250138]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00046618610919536515, -0.0047103894832499806, 0.0017042393008213942]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00155898905985142, 0.0010292895495758075, 0.0030947910739134426]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00048932325081760806, 0.0016552965417986809, 0.0038504101684717238]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00053799200325864774, 0.0018718849516487371, 0.00051311017517077242]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011284496182930471, 0.0035330652918018355, 0.0018721588560533164]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0002337011809471888, -0.00018871572347788461, 0.00027379064598841174]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00071298277323400766, -0.0016603599991667477, 0.0038338428477999527]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00041026945064821666, 0.0040955332722048439, 0.0012988053888785532]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001857597388902871, 0.00063895015073731987, 0.0021528695075880245]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015959123399149988, 0.0021157185286378561, 0.0018596553082392696]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015859947867516674, -0.00018979271544766388, 0.0011002708713515955]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001148203318299235, -0.0038126756801496985, 0.0014827230735596484]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015126906768870825, -0.0021437782923877258, 0.0031207395632253032]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0019053373031985279, -0.000193809676249912, 0.0022815796361274725]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011722358392004079, 0.0016790781545024361, 0.00087681839574592487]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010850077951837813, -0.0035611334727151636, 0.0030895189049737607]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00058449129710457285, 0.00039570585159525438, 0.00036223405313060095]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010586714981456256, -0.0043659821183894736, 0.0021407702517470466]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.7903357480412345e-05, 0.0041003287933282211, 0.0011374639980806806]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001839976417145337, 7.1919065385966187e-05, 0.0026275213653661981]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014900700618724766, -0.00025895105789614615, 0.0033507410271575201]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012371993801088671, 0.0020252472048602672, 0.0032638679738571093]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011192361859264561, 0.0024113946652887723, 0.0032618124831689968]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00056150202635480502, 0.0043950450115778604, 0.0024901857580937568]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015667249945371137, 0.002065084772218452, 0.0026257542955464234]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00074178158395202828, -0.0020959693662656446, 0.0037560259839765249]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016925070928466397, -0.00098285047221212331, 0.001294182051139227]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001273888214064274, -0.0037051774284733779, 0.0027334609104773771]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010362872168425581, 0.0033064031713480996, 0.002899701012990437]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00028004222725176308, -0.0010485778227496672, 0.004003673884862253]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017989797535276205, -0.0020160880709871446, 0.0018776442023007141]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [5.6120877547650213e-05, 0.003333000827266292, 0.0007781617992920441]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00046656845545536081, -0.0047440633145860922, 0.0025841079365616034]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [8.3380503105285735e-05, 0.0047081999365623933, 0.0017369285230742376]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-1.4401700520268082e-05, 0.0047416276164961111, 0.0025534468258604833]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.3254817548634591e-05, 0.0041483071117937457, 0.0031288433586609469]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00099879232834752568, -0.00089384539386466017, 0.0037653825370794185]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00064473644510674251, -0.00083803628550028673, 0.00038939647366840785]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015962873897009196, -0.0010747074355567032, 0.0031834062473293321]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016989821792886685, 0.0012186542192615792, 0.0027214318399615234]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00021316806263830374, 0.00021599280146716995, 0.0040429919142712569]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00021518551481905968, 0.002580434771919883, 0.00057423698776745604]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00043642691896052775, 0.0037242363123317929, 0.0010774123614871692]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014424226914583138, -0.0016206904591572759, 0.0010046901108133064]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00017149882036853926, 0.0010368979044183756, 0.0039990658904379998]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00023625869202868817, -0.00019959983585587622, 0.0040442074683392998]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015179211914481019, -0.003292655225975489, 0.0024868021012632211]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00092085509962179751, 0.0038538964027578322, 0.0017289129641699374]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00070364840940123792, 0.0030372616840600767, 0.00092128038914544266]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00039837490541796592, -0.0034016035444378078, 0.0035158664370769973]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00039420026198709861, -0.0033386122914859195, 0.00079543470912469042]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00061084334917772451, -0.0041172417533004357, 0.0031108086575087767]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013661858408059329, -0.002885565791314504, 0.003077192227312316]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00035566180156572293, -0.0025578319709861964, 0.00056066005369939209]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017858596721355719, -0.0017787852682273912, 0.002639552898645715]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [9.21856059269365e-05, 0.0026332828980502143, 0.0037366281298278998]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00079026027200371413, -0.004640142223321723, 0.0019753053191195703]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011904947403651195, -0.0013951521776392375, 0.00073131500785813988]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010924916598843593, -0.0022524076398893356, 0.00079831010183020463]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015436882997122705, -0.0030922398952515822, 0.001721629638203884]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010919979460011671, -0.0022518399302801874, 0.0035315210477679061]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00038808662593214428, 0.0010354881508931508, 0.00035124864715745086]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013781657322088044, -0.001811991068359875, 0.0033623480979137581]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00068389522192991098, 0.0039645463892323167, 0.0028522404731456019]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00027672013373466716, -0.0010079745201345696, 0.00031552352251369795]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00062863470645320224, 0.0028126548450199207, 0.0035096307735307626]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013041620538609805, 0.00046275111761443454, 0.00080614215381454349]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [5.5986216025991341e-05, 0.0033866607711389818, 0.0035013288461995984]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012695110242764345, 0.00043454165884482872, 0.0035447689571837652]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00094364796622259698, 0.0023816133679745413, 0.0008670222991740183]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0006327922935152751, -0.00081914396226916934, 0.0039375001419049436]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00021406676708681497, 0.00023212275794235346, 0.00027372495787140517]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018824977516625552, -3.1349621629492863e-05, 0.0018772094962105847]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00054531950300183111, 0.0020612070469784478, 0.0037532697793801091]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0007603507734543234, -0.0029643212549357719, 0.00078821144891201111]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00035715587929877724, -0.0026052526927662373, 0.0037588226458008843]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015607971879943033, -0.0022720802469567672, 0.0013238233254945584]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015344256927979449, 0.00066258833538747688, 0.0011066044008808487]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00085766008673390163, 0.0015871073749535287, 0.0006158350175150928]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00031716183087746866, 0.0046758348050038078, 0.0023103641252846048]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001501042736202902, 0.0025772836866874158, 0.0020841624670506573]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00092133672488486495, 0.00095578720123110008, 0.0037512607601234431]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010553542989258438, 0.00087521050501779166, 0.0006403664855298306]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017139098965978316, -0.00053285475270554506, 0.0030069878911365561]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00077738196585876325, -0.002035506281663883, 0.00057658421744976999]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012583150157700796, 0.0028031035235087532, 0.0014332119197259907]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017383200154550687, 0.0012204447584597822, 0.0017313954037999272]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013628023511389098, -0.0030751397915625396, 0.0013369912473710083]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015204454329335105, 0.00061575914710061436, 0.0032354594120059597]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0019016765604083045, -0.00045485754306456779, 0.0019437470968952106]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00062902011648286631, -0.00042536918450970898, 0.0003674861191265645]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00093817587160118985, 0.00016470164223731274, 0.0038057216227203438]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00098337126886815151, -0.0002548057434867962, 0.00052910135178992177]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012634859857331674, -0.00090060329990093897, 0.00074856149053133172]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016740694240861514, -0.0027444814503823512, 0.0018969195925149997]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00057776230860694848, 0.00043080552212665217, 0.0039535750217313051]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00013410061157742882, 0.0017709430482510194, 0.00039746959737673522]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0006133738754617857, -0.00040584897746169193, 0.0039577951038241516]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010691034670924494, -0.0013916640940809036, 0.0036817719433463198]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017018240127126549, -0.00055306500824078646, 0.0012901303038842329]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012236608036533228, 0.0032691937270195328, 0.0025071248735121692]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015612764025186516, -0.0025389343547575767, 0.0029050829943934099]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00082682016410188478, -0.0040617834132917786, 0.0013220367948076901]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010212229101531117, 0.0031208633477979074, 0.0012584845723674436]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00042834638820638991, 0.0033431500790066329, 0.0008912667134372324]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011442819655139655, -0.004097897223570816, 0.0025737862896331341]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010591525144694135, -0.002754776149267636, 0.0034294325271372154]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012578444485640038, 0.0026514384014693906, 0.0029646723296616554]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014136291658364195, -0.0036684832052370185, 0.0023288428206566093]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00041488339832048554, 0.0035595136163578023, 0.0033170014922626681]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017640087567834641, -0.0023964132573792507, 0.002103912863438224]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012314700935263784, -0.00055108985558849713, 0.0036133755079716841]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017093887579747596, 0.00033188353471289434, 0.0029502692806199935]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00084114330221403714, -0.0043366439303692151, 0.0027767600803147862]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00013495604536492578, 0.0018433105947201077, 0.0038986591575976906]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016305854241465236, -0.0017407028284124409, 0.0030277255207953151]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015867104067764377, 0.0022449776799165233, 0.0022668847362961072]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00098523792266202916, 0.0035027865413551082, 0.0014730847219510284]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00055274488937839328, 0.00085411529303590947, 0.0039312438966355124]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00031791613544484258, -0.0018321178855309473, 0.0039113822304070005]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0019018229664063005, -0.00061133913266357524, 0.0023775588526014288]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00068694961618698833, 0.00078007246476623844, 0.00042555095469601497]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011065879425943457, -0.003467100930749094, 0.0012191962438469596]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013449632922378299, 0.0012666251620763748, 0.0033423193785829183]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00073163141645276599, 0.0042738817635391019, 0.0021021893996752113]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017250761432173127, 0.00053866456467154531, 0.001440293023031303]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00076631494866225946, -0.003043717679126859, 0.0035175789753922986]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013081504647332088, -0.00041121112603246802, 0.00077244771445594677]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013900184049271428, -0.0020445064344798355, 0.0010247726689349326]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017980122386867484, 0.00080368573308560768, 0.0017591151107954732]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00085177728629183709, 0.0016376915809681943, 0.0036874737939032176]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0009709556744372012, 0.0036823071556358602, 0.0026759061223804257]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013608706615946611, -0.003734519041108907, 0.0018709709397086356]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013813878676580654, 0.0028696837320695296, 0.0018410416150975166]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018011308419058107, 0.00090125132267921434, 0.0024818559889031272]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00053119937963710007, 0.0022747754185096598, 0.00059544108320766509]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00044932955889270902, -0.0044209319029108437, 0.0013846336826769247]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00046564723577657889, -0.0017638386962302781, 0.00043201150204605007]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017034820775008049, -9.5411183573806504e-05, 0.0030122884329947517]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0005126478975131638, 0.0014677255734979607, 0.00043788357270608852]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00064334952259196372, -0.0012608944176741709, 0.00042138182932990225]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001596862057980445, 0.0014059194240459076, 0.0014035263632007041]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017677853929094227, 0.00011773229026762057, 0.0014718707040810861]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012094989315837371, 0.0020726996602419747, 0.0010262916315018718]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018293921696636293, 0.00048201962806097175, 0.0025545956154798674]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00081244045054090698, 0.0024265028385427757, 0.003521110824483109]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011178979631737839, 0.0012774003671564163, 0.00074626687916873585]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018904238852183403, -0.0012746867146089013, 0.0020640594052274979]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00078662584283205154, -0.003448458146778478, 0.0033623482820570863]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00079561600183764903, -0.0033667386594144685, 0.00094501963659901966]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014716221758925814, 0.0018534487433855894, 0.0029801606192178072]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018008148187284758, -0.0016245391907785415, 0.0016826549349789005]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00037957229002175369, 0.0042801764942865918, 0.0028641600100767742]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013927952066291626, 0.0028901236140065748, 0.0023548294394098637]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001751524510623827, 0.0014057154132503878, 0.0023276323972139237]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018861902441765642, -0.0010224226614389538, 0.0024289020620392415]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001235576286831107, 0.0024500695049573663, 0.0012037471920062965]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010516028308592646, 0.0012949161524461272, 0.0036142546846556697]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013972588318227743, 0.0013481614604048408, 0.0010521801016737291]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00096419652198838097, 0.0039167388235326721, 0.0021289725403893208]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00036036434596732294, 0.0044204347570632654, 0.0015609835528536521]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013182917182848553, -0.00098997922257097791, 0.0035191059904515695]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001013535741553854, 0.00012772423156338903, 0.0005550273528102266]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016002700544296969, 0.0017859075201340073, 0.0015932106921026214]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00078731455943940821, 0.0032058376072464684, 0.0032425771462496035]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001860409078170743, -0.0016833142789725757, 0.0021244111593188594]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010463521323369233, -0.002671125714392427, 0.00086903107820859404]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
plants:
  []
factories:
  []
output:
  interval_s: 10.300000000000001
  vtk: false
  probes: []
  progress_interval_s: 5
  checkpoint_every: 0
divergence:
  max_overlap_fraction: 1
